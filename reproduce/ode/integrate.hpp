#pragma once
// Output-driven CVODE integration with root events: advance through a list of output
// times; at every located root record the event and restart CVODE there (CVodeReInit), so
// that no step straddles a kink of the right-hand side (the min() bridges of Table 2, the
// e_coh clamp, the J_coll,c floor). Roots listed as stops end the integration.

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "reproduce/ode/sundials.hpp"

namespace cgcm::ode {

// How the granular temperature is carried by the integrator (hard cases: T -> 0).
enum class TForm {
  log_T,        // y = ln T: T > 0 by construction, relative accuracy at any scale (default)
  constrained,  // y = T with CVODE's inequality constraint T > 0 (CVodeSetConstraints 2.0)
};

// The state variable y of a scalar temperature equation dT/dt = f(T) in either TForm.
struct TemperatureVariable {
  TForm form = TForm::log_T;
  [[nodiscard]] double T(double y) const { return form == TForm::log_T ? std::exp(y) : y; }
  [[nodiscard]] double y(double T) const { return form == TForm::log_T ? std::log(T) : T; }
  // dy/dt = (dT/dt) / T for ln T, dT/dt otherwise.
  [[nodiscard]] Rhs rhs(std::function<double(double T)> dTdt) const {
    return [dTdt = std::move(dTdt), *this](double, const double* y, double* ydot) {
      const double T_ = T(y[0]);
      const double dT = dTdt(T_);
      ydot[0] = form == TForm::log_T ? dT / T_ : dT;
    };
  }
  // Tolerances on y; the constrained form adds CVODE's T > 0 constraint.
  [[nodiscard]] CvodeOptions options(double rtol, double atol) const {
    CvodeOptions co;
    co.rtol = rtol;
    co.atol = {atol};
    if (form == TForm::constrained) co.constraints = {2.0};
    return co;
  }
};

struct Event {
  double t = 0.0;
  std::vector<double> y;  // state at the root
  std::vector<int> info;  // CVodeGetRootInfo: +1 rising, -1 falling, 0 not this root
};

struct RunResult {
  int flag = 0;  // last CVODE flag: >= 0 success; 2 here means a stop root ended the run
  bool stopped = false;
  std::vector<Event> events;
  SolverStats stats;
};

using SampleFn = std::function<void(double t, const std::vector<double>& y)>;

// Advance cv through t_out (ascending, > cv.t()); sample(t, y) at each output time reached.
// A root i with stop_root[i] true ends the run (flag 2, stopped = true), others restart.
RunResult run_with_events(Cvode& cv, const std::vector<double>& t_out, const SampleFn& sample,
                          const std::vector<bool>& stop_root = {});

// n values from a to b, geometric.
std::vector<double> geometric_times(double a, double b, int n);

}  // namespace cgcm::ode
