#pragma once
// Homogeneous cooling against Haff's law (used by the default and the slow test).
//   dT/dt = -(2/(3 rho_s phi)) J,  J = (12/sqrt(pi)) phi^2 g0 (1 - e_eff^2) rho_s T^{3/2} / d
//   => d(1/sqrt(T))/dt = K/2,  K = 8 phi g0 (1 - e_eff^2) / (sqrt(pi) d)
// with g0 of eq. (3.6) and e_eff = e_p - 1.5 mu_p exp(-3 mu_p) of eq. (3.16).
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "solver/dem/system.hpp"
#include "tests/dem/scenes.hpp"

namespace cgcm::dem::testing {

inline double g0_eq_3_6(double phi) {
  return (1 - phi / 2) / std::pow(1 - phi, 3) + 0.58 * phi * phi / std::pow(0.61 - phi, 1.5);
}
inline double e_eff_eq_3_16(double e, double mu) { return e - 1.5 * mu * std::exp(-3 * mu); }

struct HaffResult {
  double slope_measured;  // least-squares slope of 1/sqrt(T) against t after the transient
  double slope_haff;      // K/2
  double t_over_t0_end;   // T(end)/T(start of fit)
};

// n_side^3 spheres (d = 75 um, rho = 1500, nu = 0.42, e = 0.9, stiffness youngs) at phi;
// starts from a jittered lattice, drops the first `transient` (fraction of the run) while
// the pair structure forms, then fits until T has fallen to `t_end_ratio` of its
// start-of-run value (Haff's prediction sets the run length).
inline HaffResult haff_cooling(std::size_t n_side, double phi, bool friction, double youngs, double v_rms,
                               double t_end_ratio, double transient = 0.15) {
  const double d = 75e-6, rho = 1500.0, e = 0.9, mu = friction ? 0.5 : 0.0;
  PeriodicBox box;
  Particles p = granular_gas(n_side, d, phi, rho, v_rms, 42, box);
  if (friction) {  // start with rotational temperature = translational (I w^2 = m v^2 per axis)
    std::mt19937_64 rng(7);
    std::normal_distribution<double> g(0.0, 1.0);
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      const double sw = v_rms / std::sqrt(3.0) * std::sqrt(p.mass[i] * p.inv_inertia[i]);
      p.omega[i] = {sw * g(rng), sw * g(rng), sw * g(rng)};
    }
  }
  SystemConfig c;
  c.box = box;
  c.materials = {Material{youngs, 0.42, e, mu, rho}};
  c.effects = {friction, friction, CohesionModel::none};
  c.max_impact_speed = 3.0 * v_rms;
  {  // t_c / 25 at 3 v_rms (the Rayleigh limit is meant for dense packings)
    const double m = rho * std::numbers::pi / 6 * d * d * d, ys = youngs / (2 * (1 - 0.42 * 0.42));
    c.dt = 2.8683 * std::pow(0.25 * m * m / (0.25 * d * ys * ys * c.max_impact_speed), 0.2) / 25;
    c.allow_dt_above_limit = true;
  }
  System s(c, std::move(p));
  const double ee = e_eff_eq_3_16(e, mu);
  const double k = 8 * phi * g0_eq_3_6(phi) * (1 - ee * ee) / (std::sqrt(std::numbers::pi) * d);
  const double t0 = granular_temperature(s.particles());
  const double t_run = (1 / std::sqrt(t_end_ratio) - 1) / std::sqrt(t0) * 2 / k;  // Haff from T0
  const std::size_t steps = static_cast<std::size_t>(t_run / s.dt());
  const std::size_t skip = static_cast<std::size_t>(transient * static_cast<double>(steps));
  std::vector<double> ts, ys;
  double t_fit0 = 0.0;
  for (std::size_t n = 0; n < steps; ++n) {
    s.step();
    if (n >= skip && n % 10 == 0) {
      const double t = granular_temperature(s.particles());
      if (ts.empty()) t_fit0 = t;
      ts.push_back(s.time());
      ys.push_back(1 / std::sqrt(t));
    }
  }
  double mt = 0, my = 0;
  for (std::size_t i = 0; i < ts.size(); ++i) { mt += ts[i]; my += ys[i]; }
  mt /= static_cast<double>(ts.size());
  my /= static_cast<double>(ts.size());
  double sty = 0, stt = 0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    sty += (ts[i] - mt) * (ys[i] - my);
    stt += (ts[i] - mt) * (ts[i] - mt);
  }
  return {sty / stt, 0.5 * k, granular_temperature(s.particles()) / t_fit0};
}

}  // namespace cgcm::dem::testing
