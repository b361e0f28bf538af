#include "reproduce/ode/compaction_dilation.hpp"

#include <cmath>

#include "closures/non_cohesive.hpp"

namespace cgcm::ode {

using closures::Parameters;

double compaction_dTdt(const Parameters& p, double phi, double T, double div_us) {
  const double P = closures::production(phi, T, div_us, 0.0, p);
  const double J = closures::dissipation(phi, T, div_us, p);
  return (P - J) / (1.5 * p.rho_s * phi);
}

CompactionResult integrate_compaction(const Parameters& p, double phi0, double T0, double div_us,
                                      const std::vector<double>& t_out, const CompactionOptions& opts) {
  const bool logs = opts.form == TForm::log_T;
  auto state = [logs](const double* y, double& phi, double& T) {
    phi = logs ? std::exp(y[0]) : y[0];
    T = logs ? std::exp(y[1]) : y[1];
  };
  Rhs rhs = [&, logs](double, const double* y, double* ydot) {
    double phi = 0.0, T = 0.0;
    state(y, phi, T);
    const double dT = compaction_dTdt(p, phi, T, div_us);
    ydot[0] = logs ? -div_us : -phi * div_us;
    ydot[1] = logs ? dT / T : dT;
  };
  CvodeOptions co;
  co.rtol = opts.rtol;
  co.atol = {opts.atol};
  if (!logs) {
    co.constraints = {2.0, 2.0};
    co.atol = {opts.atol, opts.atol};
  }
  Context ctx;
  Cvode cv(ctx, rhs, 0.0, {logs ? std::log(phi0) : phi0, logs ? std::log(T0) : T0}, co);
  const double e = closures::effective_restitution(p);
  if (opts.locate_kinks || opts.phi_stop > 0.0) {
    cv.set_roots(3, [&, e](double, const double* y, double* g) {
      double phi = 0.0, T = 0.0;
      state(y, phi, T);
      const double Jg = closures::dissipation_gravitational(phi, T, e, p);
      const double Jc = closures::dissipation_collisional(phi, T, div_us, e, p);
      const double J0 = closures::dissipation_J0(phi, T, e, p);
      const double Ju = closures::dissipation_Ju(phi, T, e, p) * div_us;
      g[0] = opts.locate_kinks && Jg + Jc > 0.0 ? (Jg - Jc) / (Jg + Jc) : 1.0;
      g[1] = opts.locate_kinks && std::abs(J0) + std::abs(Ju) > 0.0 ? (J0 + Ju) / (std::abs(J0) + std::abs(Ju)) : 1.0;
      g[2] = opts.phi_stop > 0.0 ? phi / opts.phi_stop - 1.0 : 1.0;
    });
  }
  CompactionResult res;
  const RunResult run = run_with_events(
      cv, t_out,
      [&](double t, const std::vector<double>& y) {
        double phi = 0.0, T = 0.0;
        state(y.data(), phi, T);
        res.samples.push_back({t, phi, T});
      },
      {false, false, true});
  res.flag = run.flag;
  res.stopped = run.stopped;
  res.events = run.events;
  res.stats = run.stats;
  return res;
}

}  // namespace cgcm::ode
