#pragma once
// Issue 7, item 5: the homogeneous-cooling ODE of the closures (system 1, integrated by
// CVODE) against a DEM granular gas at the same phi, e_p, mu_p (no gas, no gravity).
//
// DEM side: a scene (solver/scene) with a random non-overlapping start and Maxwellian
// velocities, d = 75 um, rho_s = 1500, nu = 0.42, e_p = 0.9, Hertz-Mindlin (mu_p > 0:
// friction + rotation, with initial angular velocities giving a rotational temperature equal
// to the translational one, accuracy::spin_at_equipartition as in tests/dem/haff.hpp).
// dt = t_c/25 at 3 v_rms (allow_dt_above_limit). Haff's K and decay time and the slope fit:
// reproduce/accuracy/gas.hpp.
// T_DEM = (1/(3N)) sum |v_i - <v>|^2 (errata #2).
//
// Transient: the start has no collisional pair structure (random sequential addition, not
// the contact value g0 of a gas), a Maxwellian instead of the homogeneous-cooling velocity
// distribution and, with friction, a rotational temperature not yet at the ratio the
// translational-rotational exchange sets. All relax within a few collisions per particle,
// so the DEM runs `transient_collisions` Enskog collisions per particle
//   omega_E = 24 phi g0 sqrt(T) / (sqrt(pi) d)   (g0 of eq. 3.6)
// before the ODE starts from the DEM's T at that instant.
//
// ODE side: closures::Parameters with g = 0 (no gravitational branch: J_coll = J_0 with
// e_eff of eq. 3.16 and g0 of eq. 3.6), integrate_cooling() from T_DEM(t_s). The run lasts
// the time in which the ODE falls by `decay` (10: a decade).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "closures/kinetic_theory.hpp"
#include "closures/parameters.hpp"
#include "reproduce/accuracy/collision.hpp"
#include "reproduce/accuracy/gas.hpp"
#include "reproduce/ode/homogeneous_cooling.hpp"
#include "solver/dem/observables.hpp"
#include "solver/scene/scene_reader.hpp"
#include "solver/simulation/system_builder.hpp"

namespace cgcm::ode::test {

struct CrossCheckCase {
  double phi = 0.1;
  double mu_p = 0.0;
  double youngs = 1e6;  // the paper's soft modulus
  std::size_t n_particles = 2000;
  double v_rms = 0.2;  // initial 3D rms speed [m/s]
  double decay = 10.0;  // run until the ODE's T has fallen by this factor
  double transient_collisions = 5.0;
  int n_samples = 40;
  std::uint64_t seed = 11;
  // g0 of the ODE (eq. 3.6): alpha_g0 = 0.58 is the paper's; 0 leaves Carnahan-Starling
  double alpha_g0 = 0.58;
};

struct CrossCheckRow {
  double t;      // since the ODE start [s]
  double T_dem;  // [m^2/s^2]
  double T_ode;
  double T_rot;  // DEM rotational temperature (I/m) <|w|^2>/3 [m^2/s^2]
};

struct CrossCheck {
  std::size_t n = 0;             // particles in the DEM
  double t_start = 0.0;          // DEM time at which the ODE starts [s]
  double T_initial = 0.0;        // DEM T at t = 0
  double T_start = 0.0;          // DEM T at t_start (= the ODE's T0)
  double contact_over_free = 0;  // Hertz t_c at the rms relative speed times omega_E, at t_start
  double rate_ratio = 0.0;       // fitted slope of 1/sqrt(T_DEM) over the run / the ODE's (Haff) slope
  int cvode_flag = 0;
  std::vector<CrossCheckRow> rows;
  double wall_s = 0.0;
  [[nodiscard]] double ratio_end() const { return rows.back().T_dem / rows.back().T_ode; }
  [[nodiscard]] double max_abs_log_ratio() const {
    double m = 0.0;
    for (const auto& r : rows) m = std::max(m, std::abs(std::log(r.T_dem / r.T_ode)));
    return m;
  }
};

// Tolerance. A relative error delta in the cooling rate (the slope of 1/sqrt(T)) moves
// T(t) after the ODE has decayed by `decay` (tau = sqrt(decay) - 1) to
//   T_DEM/T_ODE = (1 + tau)^2 / (1 + (1 -/+ delta) tau)^2.
// delta = 0.05 + t_c omega_E:
//   0.05: what the Enskog rate of kinetic theory is good for in this DEM with short
//     contacts (tests/dem/haff_test.cpp: finite-N noise ~1 %, non-Gaussian velocities and
//     velocity correlations that grow as the gas cools, a few %; measured 0.96-1.02 there);
//   t_c omega_E (at the ODE start; it falls as T^0.4 during the run): the fraction of time a
//     particle spends in contact, during which it cannot collide; kinetic theory assumes
//     instantaneous collisions, so finite contacts lower the collision rate by up to this much.
struct Band {
  double lo, hi;
};
inline Band ratio_band(double delta, double decay) {
  const double tau = std::sqrt(decay) - 1.0;
  const double a = (1.0 + tau) * (1.0 + tau);
  return {a / ((1.0 + (1.0 + delta) * tau) * (1.0 + (1.0 + delta) * tau)),
          a / ((1.0 + (1.0 - delta) * tau) * (1.0 + (1.0 - delta) * tau))};
}
inline constexpr double kinetic_rate_tolerance = 0.05;

inline double dem_temperature(const dem::Particles& p) { return dem::granular_temperature(p); }

inline double dem_rotational_temperature(const dem::Particles& p) {
  double s = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) s += cgcm::norm2(p.omega[i]) / (p.inv_inertia[i] * p.mass[i]);
  return s / (3.0 * static_cast<double>(p.n_owned));
}

inline closures::Parameters cross_check_parameters(const CrossCheckCase& c) {
  closures::Parameters p;
  p.d = accuracy::diameter;  // the particles of accuracy::pair_contact_time
  p.rho_s = accuracy::density;
  p.e_p = 0.9;
  p.mu_p = c.mu_p;
  p.g = 0.0;  // no gravity: the ODE is the J_0 (Haff) branch
  p.alpha_g0 = c.alpha_g0;
  return p;
}

// Enskog collision frequency per particle.
inline double enskog_frequency(const closures::Parameters& p, double phi, double T) {
  return 24.0 * phi * closures::radial_distribution(phi, p) * std::sqrt(T) / (std::sqrt(std::numbers::pi) * p.d);
}

// Step 1: the DEM granular gas of a case, through a scene (solver/scene), with the spins at
// equipartition when frictional.
inline dem::System build_cross_check_system(const CrossCheckCase& c, const closures::Parameters& par) {
  const double d = par.d, rho = par.rho_s, nu = accuracy::poisson;
  const bool friction = c.mu_p > 0.0;
  // Box edge in diameters for n_particles at phi.
  const double edge = std::cbrt(static_cast<double>(c.n_particles) * std::numbers::pi / 6.0 / c.phi);
  // dt = t_c / 25 at 3 v_rms (the Rayleigh limit is meant for dense packings).
  const double dt = accuracy::pair_contact_time(c.youngs, 3.0 * c.v_rms) / 25.0;
  char text[2048];
  std::snprintf(text, sizeof text,
                "name = \"ode_dem_cross_check\"\nseed = %llu\n"
                "[domain]\nsize = [%.12g, %.12g, %.12g]\nunit = \"d\"\n"
                "[material]\nd = %.6g\nrho_p = %.6g\nY_soft = %.6g\nnu = %.6g\ne_p = %.6g\nmu_p = %.6g\n"
                "[effects]\ngravity = false\nfriction = %s\nrotation = %s\ncohesion = \"off\"\n"
                "[initial]\nkind = \"random\"\nphi = %.6g\nspeed_rms = %.6g\n"
                "[time_step]\nrule = \"explicit\"\ndt = %.12g\nmax_impact_speed = %.6g\nallow_dt_above_limit = true\n"
                "[run]\nunit = \"s\"\nduration = 1.0\n",
                static_cast<unsigned long long>(c.seed), edge, edge, edge, d, rho, c.youngs, nu, par.e_p, c.mu_p,
                friction ? "true" : "false", friction ? "true" : "false", c.phi, c.v_rms, dt, 3.0 * c.v_rms);
  const scene::Scene sc = scene::parse_scene(text, "ode_dem_cross_check.toml");
  dem::System s = simulation::build_system(sc);
  auto& P = s.particles();
  if (friction) {  // rotational temperature = translational: I w^2 = m v^2 per axis, v_axis^2 = T
    const double T = dem_temperature(P);
    accuracy::spin_at_equipartition(P, c.seed + 101,
                                    [&](std::size_t i) { return std::sqrt(T * P.mass[i] * P.inv_inertia[i]); });
    s.refresh_forces();
  }
  return s;
}

// Step 2, the transient: advance in chunks of ~1/20 collision until transient_collisions per particle.
inline void run_transient(dem::System& s, const CrossCheckCase& c, const closures::Parameters& par) {
  double collisions = 0.0;
  while (collisions < c.transient_collisions) {
    const double T = dem_temperature(s.particles());
    const double chunk = 0.05 / enskog_frequency(par, c.phi, T);
    const auto steps = std::max<std::size_t>(1, static_cast<std::size_t>(chunk / s.dt()));
    s.run(steps);
    collisions += enskog_frequency(par, c.phi, 0.5 * (T + dem_temperature(s.particles()))) *
                  static_cast<double>(steps) * s.dt();
  }
}

// Step 3: the ODE from T_DEM(t_start) over its decay time (Haff: T = T0 / (1 + K sqrt(T0) t / 2)^2)
// and the DEM advanced to each of its sample times; returns K.
inline double run_beside_ode(dem::System& s, const CrossCheckCase& c, const closures::Parameters& par, CrossCheck& r) {
  const double K = accuracy::haff_rate(c.phi, closures::radial_distribution(c.phi, par),
                                       closures::effective_restitution(par), par.d);
  const double t_run = accuracy::haff_time(K, r.T_start, 1.0 / c.decay);
  std::vector<double> t_out;
  for (int k = 1; k <= c.n_samples; ++k) t_out.push_back(t_run * k / c.n_samples);
  CoolingOptions co;
  co.rtol = 1e-8;
  co.atol = 1e-12;
  const CoolingResult ode = integrate_cooling(par, c.phi, r.T_start, t_out, co);
  r.cvode_flag = ode.flag;
  r.rows.push_back({0.0, r.T_start, r.T_start, dem_rotational_temperature(s.particles())});
  for (std::size_t k = 0; k < t_out.size() && k < ode.samples.size(); ++k) {
    const auto target = static_cast<std::uint64_t>(std::llround((r.t_start + t_out[k]) / s.dt()));
    while (s.steps() < target) s.step();
    r.rows.push_back({s.time() - r.t_start, dem_temperature(s.particles()), ode.samples[k].T,
                      dem_rotational_temperature(s.particles())});
  }
  return K;
}

inline CrossCheck run_cross_check(const CrossCheckCase& c) {
  const auto wall0 = std::chrono::steady_clock::now();
  const closures::Parameters par = cross_check_parameters(c);
  dem::System s = build_cross_check_system(c, par);
  CrossCheck r;
  r.n = s.particles().n_owned;
  r.T_initial = dem_temperature(s.particles());
  run_transient(s, c, par);
  r.t_start = s.time();
  r.T_start = dem_temperature(s.particles());
  // contact time at the rms relative speed sqrt(6 T) over the free time
  r.contact_over_free = accuracy::pair_contact_time(c.youngs, std::sqrt(6.0 * r.T_start)) *
                        enskog_frequency(par, c.phi, r.T_start);
  const double K = run_beside_ode(s, c, par, r);
  // Least-squares slope of 1/sqrt(T_DEM) against t, over the ODE's Haff slope K/2.
  std::vector<double> ts, ys;
  for (const auto& row : r.rows) {
    ts.push_back(row.t);
    ys.push_back(1.0 / std::sqrt(row.T_dem));
  }
  r.rate_ratio = accuracy::least_squares_slope(ts, ys) / (0.5 * K);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

inline void print_cross_check(const CrossCheckCase& c, const CrossCheck& r, bool table) {
  std::printf("  phi %.2f mu_p %.1f Y %.0e alpha_g0 %.2f v_rms %.2f N %zu: T0 %.4g -> ODE start %.4g at t_s %.3g s (t_c omega_E %.3f)\n",
              c.phi, c.mu_p, c.youngs, c.alpha_g0, c.v_rms, r.n, r.T_initial, r.T_start, r.t_start, r.contact_over_free);
  if (table) {
    std::printf("    %10s %12s %12s %8s %8s\n", "t [s]", "T_DEM", "T_ODE", "DEM/ODE", "Trot/T");
    for (std::size_t k = 0; k < r.rows.size(); k += std::max<std::size_t>(1, r.rows.size() / 8))
      std::printf("    %10.4g %12.5g %12.5g %8.4f %8.3f\n", r.rows[k].t, r.rows[k].T_dem, r.rows[k].T_ode,
                  r.rows[k].T_dem / r.rows[k].T_ode, r.rows[k].T_rot / r.rows[k].T_dem);
  }
  std::printf("    T_DEM/T_ODE at the end (ODE decay %.0fx, DEM %.2fx): %.4f; max |ln ratio| %.4f; "
              "Haff-slope ratio %.4f; CVODE flag %d; %.1f s\n",
              c.decay, r.rows.front().T_dem / r.rows.back().T_dem, r.ratio_end(), r.max_abs_log_ratio(), r.rate_ratio,
              r.cvode_flag, r.wall_s);
}

}  // namespace cgcm::ode::test
