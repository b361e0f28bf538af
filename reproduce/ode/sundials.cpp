#include "reproduce/ode/sundials.hpp"

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace cgcm::ode {

namespace {

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string(what) + " failed with flag " + std::to_string(flag));
}

template <class T>
T* check_ptr(T* p, const char* what) {
  if (p == nullptr) throw std::runtime_error(std::string(what) + " returned null");
  return p;
}

bool all_finite(const double* v, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

SolverStats& SolverStats::operator+=(const SolverStats& o) {
  steps += o.steps;
  step_attempts += o.step_attempts;
  rhs_evals += o.rhs_evals;
  rhs_evals_jac += o.rhs_evals_jac;
  err_test_fails += o.err_test_fails;
  newton_iters += o.newton_iters;
  newton_conv_fails += o.newton_conv_fails;
  jac_evals += o.jac_evals;
  root_evals += o.root_evals;
  restarts += o.restarts;
  backtracks += o.backtracks;
  wall_s += o.wall_s;
  return *this;
}

std::string SolverStats::summary() const {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "steps=%ld attempts=%ld rhs=%ld rhs_jac=%ld err_test_fails=%ld newton_iters=%ld "
                "newton_conv_fails=%ld jac_evals=%ld root_evals=%ld restarts=%ld wall=%.3g s",
                steps, step_attempts, rhs_evals, rhs_evals_jac, err_test_fails, newton_iters,
                newton_conv_fails, jac_evals, root_evals, restarts, wall_s);
  return buf;
}

// ---------------------------------------------------------------- Context, Vector
Context::Context() { check(SUNContext_Create(nullptr, &ctx_), "SUNContext_Create"); }
Context::~Context() { SUNContext_Free(&ctx_); }

Vector::Vector(const Context& ctx, const std::vector<double>& values) : n_(values.size()) {
  v_ = check_ptr(N_VNew_Serial(static_cast<sunindextype>(n_), ctx.get()), "N_VNew_Serial");
  assign(values);
}
Vector::~Vector() {
  if (v_ != nullptr) N_VDestroy(v_);
}
double* Vector::data() { return N_VGetArrayPointer(v_); }
std::vector<double> Vector::values() const {
  const double* d = N_VGetArrayPointer(v_);
  return {d, d + n_};
}
void Vector::assign(const std::vector<double>& values) {
  if (values.size() != n_) throw std::invalid_argument("Vector::assign: size mismatch");
  double* d = N_VGetArrayPointer(v_);
  for (std::size_t i = 0; i < n_; ++i) d[i] = values[i];
}

// ---------------------------------------------------------------- CVODE
int Cvode::rhs_cb(double t, N_Vector y, N_Vector ydot, void* user) {
  auto* self = static_cast<Cvode*>(user);
  try {
    self->rhs_(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  } catch (...) {
    return 1;
  }
  return all_finite(N_VGetArrayPointer(ydot), self->n_) ? 0 : 1;
}

int Cvode::root_cb(double t, N_Vector y, double* g, void* user) {
  auto* self = static_cast<Cvode*>(user);
  try {
    self->roots_(t, N_VGetArrayPointer(y), g);
  } catch (...) {
    return -1;
  }
  return 0;
}

Cvode::Cvode(const Context& ctx, Rhs rhs, double t0, const std::vector<double>& y0, CvodeOptions opts)
    : rhs_(std::move(rhs)), n_(y0.size()), y_(ctx, y0), t_(t0) {
  mem_ = check_ptr(CVodeCreate(opts.method == Method::bdf ? CV_BDF : CV_ADAMS, ctx.get()), "CVodeCreate");
  check(CVodeInit(mem_, &Cvode::rhs_cb, t0, y_.get()), "CVodeInit");
  check(CVodeSetUserData(mem_, this), "CVodeSetUserData");
  if (opts.atol.size() == 1) {
    check(CVodeSStolerances(mem_, opts.rtol, opts.atol[0]), "CVodeSStolerances");
  } else if (opts.atol.size() == n_) {
    Vector atol(ctx, opts.atol);
    check(CVodeSVtolerances(mem_, opts.rtol, atol.get()), "CVodeSVtolerances");
  } else {
    throw std::invalid_argument("CvodeOptions::atol: give one value or one per component");
  }
  A_ = check_ptr(SUNDenseMatrix(static_cast<sunindextype>(n_), static_cast<sunindextype>(n_), ctx.get()),
                 "SUNDenseMatrix");
  LS_ = check_ptr(SUNLinSol_Dense(y_.get(), A_, ctx.get()), "SUNLinSol_Dense");
  check(CVodeSetLinearSolver(mem_, LS_, A_), "CVodeSetLinearSolver");
  check(CVodeSetMaxNumSteps(mem_, opts.max_steps), "CVodeSetMaxNumSteps");
  check(CVodeSetMaxHnilWarns(mem_, -1), "CVodeSetMaxHnilWarns");
  if (opts.max_step > 0.0) check(CVodeSetMaxStep(mem_, opts.max_step), "CVodeSetMaxStep");
  if (opts.init_step > 0.0) check(CVodeSetInitStep(mem_, opts.init_step), "CVodeSetInitStep");
  if (!opts.constraints.empty()) {
    if (opts.constraints.size() != n_) throw std::invalid_argument("CvodeOptions::constraints: size");
    Vector c(ctx, opts.constraints);
    check(CVodeSetConstraints(mem_, c.get()), "CVodeSetConstraints");  // CVODE keeps a copy
  }
}

Cvode::~Cvode() {
  CVodeFree(&mem_);
  if (LS_ != nullptr) SUNLinSolFree(LS_);
  if (A_ != nullptr) SUNMatDestroy(A_);
}

void Cvode::set_roots(int n_roots, RootFn g) {
  roots_ = std::move(g);
  n_roots_ = n_roots;
  check(CVodeRootInit(mem_, n_roots, n_roots > 0 ? &Cvode::root_cb : nullptr), "CVodeRootInit");
}

void Cvode::set_stop_time(double t_stop) { check(CVodeSetStopTime(mem_, t_stop), "CVodeSetStopTime"); }

int Cvode::advance(double t_out) {
  const auto t0 = Clock::now();
  const int flag = CVode(mem_, t_out, y_.get(), &t_, CV_NORMAL);
  wall_ += seconds_since(t0);
  return flag;
}

void Cvode::reinit(double t0, const std::vector<double>& y0) {
  done_ += segment_stats();
  done_.restarts += 1;
  y_.assign(y0);
  t_ = t0;
  check(CVodeReInit(mem_, t0, y_.get()), "CVodeReInit");
}

std::vector<int> Cvode::root_info() const {
  std::vector<int> info(static_cast<std::size_t>(n_roots_), 0);
  if (n_roots_ > 0) check(CVodeGetRootInfo(mem_, info.data()), "CVodeGetRootInfo");
  return info;
}

SolverStats Cvode::segment_stats() const {
  SolverStats s;
  CVodeGetNumSteps(mem_, &s.steps);
  CVodeGetNumRhsEvals(mem_, &s.rhs_evals);
  CVodeGetNumErrTestFails(mem_, &s.err_test_fails);
  CVodeGetNumNonlinSolvIters(mem_, &s.newton_iters);
  CVodeGetNumNonlinSolvConvFails(mem_, &s.newton_conv_fails);
  CVodeGetNumJacEvals(mem_, &s.jac_evals);
  CVodeGetNumLinRhsEvals(mem_, &s.rhs_evals_jac);
  if (n_roots_ > 0) CVodeGetNumGEvals(mem_, &s.root_evals);
  s.step_attempts = s.steps + s.err_test_fails + s.newton_conv_fails;
  return s;
}

SolverStats Cvode::stats() const {
  SolverStats s = done_;
  s += segment_stats();
  s.wall_s = wall_;
  return s;
}

std::string Cvode::flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string out = name != nullptr ? name : "?";
  free(name);  // NOLINT: allocated by SUNDIALS with malloc
  return out;
}

// ---------------------------------------------------------------- KINSOL
namespace {
struct KinUser {
  const Residual* F;
  std::size_t n;
};
int kin_cb(N_Vector u, N_Vector f, void* user) {
  auto* k = static_cast<KinUser*>(user);
  try {
    (*k->F)(N_VGetArrayPointer(u), N_VGetArrayPointer(f));
  } catch (...) {
    return 1;
  }
  return all_finite(N_VGetArrayPointer(f), k->n) ? 0 : 1;
}
}  // namespace

std::string KinsolResult::flag_name() const {
  char* name = KINGetReturnFlagName(flag);
  std::string out = name != nullptr ? name : "?";
  free(name);  // NOLINT
  return out;
}

KinsolResult kinsol_solve(const Context& ctx, const Residual& F, const std::vector<double>& u0,
                          const KinsolOptions& opts) {
  const auto t0 = Clock::now();
  const std::size_t n = u0.size();
  KinUser user{&F, n};
  Vector u(ctx, u0);
  std::vector<double> ones(n, 1.0);
  Vector us(ctx, opts.u_scale.empty() ? ones : opts.u_scale);
  Vector fs(ctx, opts.f_scale.empty() ? ones : opts.f_scale);
  void* mem = check_ptr(KINCreate(ctx.get()), "KINCreate");
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  KinsolResult res;
  try {
    check(KINInit(mem, kin_cb, u.get()), "KINInit");
    check(KINSetUserData(mem, &user), "KINSetUserData");
    check(KINSetFuncNormTol(mem, opts.ftol), "KINSetFuncNormTol");
    check(KINSetScaledStepTol(mem, opts.steptol), "KINSetScaledStepTol");
    check(KINSetNumMaxIters(mem, opts.max_iters), "KINSetNumMaxIters");
    check(KINSetMaxSetupCalls(mem, 1), "KINSetMaxSetupCalls");  // exact Newton
    if (!opts.constraints.empty()) {
      Vector c(ctx, opts.constraints);
      check(KINSetConstraints(mem, c.get()), "KINSetConstraints");
    }
    A = check_ptr(SUNDenseMatrix(static_cast<sunindextype>(n), static_cast<sunindextype>(n), ctx.get()),
                  "SUNDenseMatrix");
    LS = check_ptr(SUNLinSol_Dense(u.get(), A, ctx.get()), "SUNLinSol_Dense");
    check(KINSetLinearSolver(mem, LS, A), "KINSetLinearSolver");
    res.flag = KINSol(mem, u.get(), opts.line_search ? KIN_LINESEARCH : KIN_NONE, us.get(), fs.get());
    KINGetNumNonlinSolvIters(mem, &res.stats.newton_iters);
    KINGetNumFuncEvals(mem, &res.stats.rhs_evals);
    KINGetNumLinFuncEvals(mem, &res.stats.rhs_evals_jac);
    KINGetNumJacEvals(mem, &res.stats.jac_evals);
    KINGetNumBacktrackOps(mem, &res.stats.backtracks);
    KINGetFuncNorm(mem, &res.fnorm);
    res.stats.steps = res.stats.newton_iters;
    res.u = u.values();
  } catch (...) {
    KINFree(&mem);
    if (LS != nullptr) SUNLinSolFree(LS);
    if (A != nullptr) SUNMatDestroy(A);
    throw;
  }
  KINFree(&mem);
  SUNLinSolFree(LS);
  SUNMatDestroy(A);
  res.stats.wall_s = seconds_since(t0);
  return res;
}

// ---------------------------------------------------------------- ARKODE ERKStep
int Erk::rhs_cb(double t, N_Vector y, N_Vector ydot, void* user) {
  auto* self = static_cast<Erk*>(user);
  try {
    self->rhs_(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  } catch (...) {
    return 1;
  }
  return all_finite(N_VGetArrayPointer(ydot), self->n_) ? 0 : 1;
}

Erk::Erk(const Context& ctx, Rhs rhs, double t0, const std::vector<double>& y0, ErkOptions opts)
    : rhs_(std::move(rhs)), n_(y0.size()), y_(ctx, y0), t_(t0) {
  mem_ = check_ptr(ERKStepCreate(&Erk::rhs_cb, t0, y_.get(), ctx.get()), "ERKStepCreate");
  check(ERKStepSetUserData(mem_, this), "ERKStepSetUserData");
  check(ERKStepSStolerances(mem_, opts.rtol, opts.atol), "ERKStepSStolerances");
  check(ERKStepSetMaxNumSteps(mem_, opts.max_steps), "ERKStepSetMaxNumSteps");
  if (opts.order > 0) check(ERKStepSetOrder(mem_, opts.order), "ERKStepSetOrder");
}

Erk::~Erk() { ERKStepFree(&mem_); }

int Erk::advance(double t_out) {
  const auto t0 = Clock::now();
  const int flag = ERKStepEvolve(mem_, t_out, y_.get(), &t_, ARK_NORMAL);
  wall_ += seconds_since(t0);
  return flag;
}

SolverStats Erk::stats() const {
  SolverStats s;
  ERKStepGetNumSteps(mem_, &s.steps);
  ERKStepGetNumStepAttempts(mem_, &s.step_attempts);
  ERKStepGetNumRhsEvals(mem_, &s.rhs_evals);
  ERKStepGetNumErrTestFails(mem_, &s.err_test_fails);
  s.wall_s = wall_;
  return s;
}

}  // namespace cgcm::ode
