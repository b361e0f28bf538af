#include "reproduce/ode/homogeneous_cooling.hpp"

#include <cmath>

#include "closures/cohesive.hpp"

namespace cgcm::ode {

using closures::Parameters;

namespace {
double restitution(const Parameters& p, double T, bool cohesive) {
  return cohesive ? closures::cohesive_restitution(T, p) : closures::effective_restitution(p);
}
}  // namespace

double cooling_dTdt(const Parameters& p, double phi, double T, bool cohesive) {
  const double D = cohesive ? closures::cohesive_dissipation(phi, T, 0.0, 0.0, p) : closures::dissipation(phi, T, 0.0, p);
  return -D / (1.5 * p.rho_s * phi);
}

double coh_clamp_temperature(const Parameters& p) {
  const double F = closures::cohesive_force_max(p);
  if (F <= 0.0) return 0.0;
  const double e = closures::effective_restitution(p);
  return p.alpha_e * F * p.d / (closures::particle_mass(p) * e * e);
}

CoolingResult integrate_cooling(const Parameters& p, double phi, double T0, const std::vector<double>& t_out,
                                const CoolingOptions& opts) {
  const bool coh = opts.cohesive && closures::cohesive_force_max(p) > 0.0;
  const TemperatureVariable var{opts.form};
  auto temperature = [var](double y) { return var.T(y); };
  Context ctx;
  Cvode cv(ctx, var.rhs([&, coh](double T) { return cooling_dTdt(p, phi, T, coh); }), 0.0, {var.y(T0)},
           var.options(opts.rtol, opts.atol));
  const double T_clamp = coh_clamp_temperature(p);
  if (opts.locate_kinks || opts.T_stop > 0.0) {
    cv.set_roots(3, [&, coh, T_clamp](double, const double* y, double* g) {
      const double T = temperature(y[0]);
      const double e = restitution(p, T, coh);
      const double Jg = closures::dissipation_gravitational(phi, T, e, p);
      const double Jc = closures::dissipation_collisional(phi, T, 0.0, e, p);
      g[0] = opts.locate_kinks && Jg + Jc > 0.0 ? (Jg - Jc) / (Jg + Jc) : 1.0;
      g[1] = opts.locate_kinks && coh ? T / T_clamp - 1.0 : 1.0;
      g[2] = opts.T_stop > 0.0 ? std::log(T / opts.T_stop) : 1.0;
    });
  }
  CoolingResult res;
  const RunResult run = run_with_events(cv, t_out, [&](double t, const std::vector<double>& y) {
    res.samples.push_back({t, temperature(y[0])});
  }, {false, false, true});
  res.stopped = run.stopped;
  res.flag = run.flag;
  res.events = run.events;
  res.stats = run.stats;
  return res;
}

}  // namespace cgcm::ode
