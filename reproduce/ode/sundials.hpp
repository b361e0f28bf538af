#pragma once
// Thin RAII wrappers around SUNDIALS 6 (serial): SUNContext, N_Vector, CVODE (BDF/Adams with
// a dense Newton solver, root finding, constraints), KINSOL (dense Newton + line search) and
// ARKODE ERKStep (explicit Runge-Kutta), with one statistics struct for all of them.
// Callbacks are std::function on raw arrays; a callback that throws or returns a non-finite
// value reports a recoverable error (SUNDIALS then retries with a smaller step).

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

struct _SUNContext;
struct _generic_N_Vector;
struct _generic_SUNMatrix;
struct _generic_SUNLinearSolver;

namespace cgcm::ode {

// Counters of one integration or solve. Fields that a solver does not have stay 0.
struct SolverStats {
  long steps = 0;              // accepted internal steps
  long step_attempts = 0;      // ERK: attempted steps (accepted + rejected)
  long rhs_evals = 0;          // f evaluations by the integrator (excluding Jacobian DQ)
  long rhs_evals_jac = 0;      // f evaluations for difference-quotient Jacobians
  long err_test_fails = 0;     // local error test failures
  long newton_iters = 0;       // nonlinear (Newton) iterations
  long newton_conv_fails = 0;  // nonlinear convergence failures
  long jac_evals = 0;          // Jacobian evaluations
  long root_evals = 0;         // root-function evaluations
  long restarts = 0;           // CVodeReInit calls (e.g. across a located kink)
  long backtracks = 0;         // KINSOL line-search backtracks
  double wall_s = 0.0;         // wall time inside the solver calls
  [[nodiscard]] long total_rhs() const { return rhs_evals + rhs_evals_jac; }
  SolverStats& operator+=(const SolverStats& o);
  [[nodiscard]] std::string summary() const;  // one line, for test logs
};

class Context {
 public:
  Context();
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  [[nodiscard]] _SUNContext* get() const { return ctx_; }

 private:
  _SUNContext* ctx_ = nullptr;
};

class Vector {
 public:
  Vector(const Context& ctx, const std::vector<double>& values);
  ~Vector();
  Vector(const Vector&) = delete;
  Vector& operator=(const Vector&) = delete;
  [[nodiscard]] _generic_N_Vector* get() const { return v_; }
  [[nodiscard]] double* data();
  [[nodiscard]] std::size_t size() const { return n_; }
  [[nodiscard]] std::vector<double> values() const;
  void assign(const std::vector<double>& values);

 private:
  _generic_N_Vector* v_ = nullptr;
  std::size_t n_ = 0;
};

// dy/dt = f(t, y); y and ydot have the system size.
using Rhs = std::function<void(double t, const double* y, double* ydot)>;
// g_i(t, y), i < n_roots.
using RootFn = std::function<void(double t, const double* y, double* g)>;

enum class Method { bdf, adams };

struct CvodeOptions {
  Method method = Method::bdf;
  double rtol = 1e-8;
  std::vector<double> atol = {1e-12};  // one value, or one per component
  long max_steps = 1000000;            // per advance() call
  double max_step = 0.0;               // 0: no limit
  double init_step = 0.0;              // 0: CVODE's estimate
  // CVODE inequality constraints, one per component (0 none, 1 >= 0, 2 > 0, -1 <= 0,
  // -2 < 0); empty: none.
  std::vector<double> constraints;
};

// CVODE flags returned by advance(): 0 CV_SUCCESS, 1 CV_TSTOP_RETURN, 2 CV_ROOT_RETURN,
// < 0 failure (name by flag_name()).
class Cvode {
 public:
  Cvode(const Context& ctx, Rhs rhs, double t0, const std::vector<double>& y0, CvodeOptions opts = {});
  ~Cvode();
  Cvode(const Cvode&) = delete;
  Cvode& operator=(const Cvode&) = delete;

  void set_roots(int n_roots, RootFn g);
  void set_stop_time(double t_stop);
  int advance(double t_out);  // CV_NORMAL to t_out (or to a root)
  // Restart from (t0, y0): CVodeReInit, keeping the counters of the previous segments.
  void reinit(double t0, const std::vector<double>& y0);
  [[nodiscard]] double t() const { return t_; }
  [[nodiscard]] std::vector<double> y() const { return y_.values(); }
  [[nodiscard]] std::vector<int> root_info() const;
  [[nodiscard]] SolverStats stats() const;
  [[nodiscard]] static std::string flag_name(int flag);

 private:
  static int rhs_cb(double t, _generic_N_Vector* y, _generic_N_Vector* ydot, void* user);
  static int root_cb(double t, _generic_N_Vector* y, double* g, void* user);
  [[nodiscard]] SolverStats segment_stats() const;
  Rhs rhs_;
  RootFn roots_;
  int n_roots_ = 0;
  std::size_t n_ = 0;
  Vector y_;
  void* mem_ = nullptr;
  _generic_SUNMatrix* A_ = nullptr;
  _generic_SUNLinearSolver* LS_ = nullptr;
  double t_ = 0.0;
  SolverStats done_{};  // counters of segments before the last reinit
  double wall_ = 0.0;
};

// F(u) = 0 with KINSOL (Newton, dense difference-quotient Jacobian, line search).
using Residual = std::function<void(const double* u, double* F)>;

struct KinsolOptions {
  double ftol = 1e-13;                // scaled residual tolerance
  double steptol = 1e-15;             // scaled step tolerance
  long max_iters = 200;
  bool line_search = true;
  std::vector<double> constraints;    // as CvodeOptions::constraints; empty: none
  std::vector<double> u_scale, f_scale;  // empty: ones
};

struct KinsolResult {
  int flag = -99;  // KINSOL flag: 0 KIN_SUCCESS, 1 KIN_INITIAL_GUESS_OK, 2 KIN_STEP_LT_STPTOL
  std::vector<double> u;
  double fnorm = 0.0;  // scaled residual norm at exit
  SolverStats stats;   // newton_iters, rhs_evals (= F evals), rhs_evals_jac, jac_evals, backtracks
  [[nodiscard]] bool ok() const { return flag >= 0; }
  [[nodiscard]] std::string flag_name() const;
};

KinsolResult kinsol_solve(const Context& ctx, const Residual& F, const std::vector<double>& u0,
                          const KinsolOptions& opts = {});

// Explicit adaptive Runge-Kutta (ARKODE ERKStep).
struct ErkOptions {
  double rtol = 1e-8;
  double atol = 1e-12;
  int order = 0;          // 0: ARKODE default (4); else 2..8 (ARKODE's default table of that order)
  long max_steps = 50000000;
};

class Erk {
 public:
  Erk(const Context& ctx, Rhs rhs, double t0, const std::vector<double>& y0, ErkOptions opts = {});
  ~Erk();
  Erk(const Erk&) = delete;
  Erk& operator=(const Erk&) = delete;
  int advance(double t_out);  // ARK_SUCCESS = 0; < 0 failure
  [[nodiscard]] double t() const { return t_; }
  [[nodiscard]] std::vector<double> y() const { return y_.values(); }
  [[nodiscard]] SolverStats stats() const;

 private:
  static int rhs_cb(double t, _generic_N_Vector* y, _generic_N_Vector* ydot, void* user);
  Rhs rhs_;
  std::size_t n_ = 0;
  Vector y_;
  void* mem_ = nullptr;
  double t_ = 0.0;
  double wall_ = 0.0;
};

}  // namespace cgcm::ode
