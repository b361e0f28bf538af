#pragma once
// Granular-gas runs for the accuracy sweeps and the DEM tests of homogeneous cooling
// (tests/dem/haff.hpp; tests/ode/dem_cooling.hpp uses Haff's law and the fit below): a
// monodisperse gas (d = 75 um, rho_s = 1500, nu = 0.42), frictionless unless mu_p > 0, in a
// periodic cube, started from a jittered lattice (dem::granular_gas), with dt = t_c(3 v_rms) / k.
//   * elastic (e_p = 1): drift of the total energy, kinetic + Hertz elastic
//     U = (8/15) Y* sqrt(r*) delta^{5/2} (the potential of eq. 2.3's elastic part)
//   * inelastic homogeneous cooling against Haff's law:
//       dT/dt = -(2/(3 rho_s phi)) J,  J = (12/sqrt(pi)) phi^2 g0 (1 - e^2) rho_s T^{3/2} / d
//       => d(1/sqrt T)/dt = K/2,  K = 8 phi g0 (1 - e^2) / (sqrt(pi) d),  g0 of eq. (3.6),
//     e = e_eff = e_p - 1.5 mu_p exp(-3 mu_p) of eq. (3.16) (= e_p when frictionless),
//     and the pressure p = (1/3V) [sum m |v - <v>|^2 + sum_pairs r_ij . f_ij] (eq. 2.15's
//     kinetic + contact parts) as Z = p / (rho_s phi T) against kinetic theory
//     Z_KT = 1 + 2 (1 + e_p) phi g0 (eq. 3.28 without cohesion).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "solver/dem/system.hpp"

namespace cgcm::accuracy {

// g0 of eq. (3.6) with Table 2's phi_c and alpha_g0 (closures::radial_distribution).
[[nodiscard]] double g0_eq_3_6(double phi);
// e_eff = e_p - 1.5 mu_p exp(-3 mu_p), eq. (3.16) (closures::effective_restitution).
[[nodiscard]] double e_eff_eq_3_16(double e_p, double mu_p);

// Haff's K = 8 phi g0 (1 - e^2) / (sqrt(pi) d): d(1/sqrt T)/dt = K/2.
[[nodiscard]] double haff_rate(double phi, double g0, double e, double d);
// The time in which Haff's law, T = T0 / (1 + K sqrt(T0) t / 2)^2, cools T0 to t_end_ratio T0.
[[nodiscard]] double haff_time(double k_haff, double t0, double t_end_ratio);
// Least-squares slope of y against t.
[[nodiscard]] double least_squares_slope(const std::vector<double>& t, const std::vector<double>& y);

// Angular velocities with the rotational temperature equal to the translational one,
// I w^2 = m v^2 per axis: each component Gaussian with standard deviation
// sigma_w(i) = sqrt(m_i / I_i) v_axis, drawn from mt19937_64(seed) in particle order (x, y, z).
// Callers pass sigma_w as they compute it (v_rms / sqrt 3 or a measured T sets v_axis).
template <class SigmaW>
void spin_at_equipartition(dem::Particles& p, std::uint64_t seed, SigmaW sigma_w) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const double sw = sigma_w(i);
    p.omega[i] = {sw * g(rng), sw * g(rng), sw * g(rng)};
  }
}

struct GasSpec {
  std::size_t n_side = 10;   // n_side^3 particles
  double phi = 0.1;
  double youngs = 1e6;       // Y [Pa]
  double restitution = 0.9;  // e_p
  double v_rms = 0.2;        // initial 3D rms speed [m/s]
  double k = 25.0;           // dt = t_c(3 v_rms) / k
  double skin_fraction = 0.3;
  unsigned seed = 42;
  // mu_p > 0: tangential friction and rotation, the spins at equipartition
  // (spin_at_equipartition, seed spin_seed; e_eff describes the rotation-translation balance,
  // not the spin-up from rest)
  double mu_p = 0.0;
  unsigned spin_seed = 7;
  // Haff cooling: sample every sample_every steps after the transient (0: steps / 400)
  std::size_t sample_every = 0;
};

// The granular gas of a spec: jittered lattice, Gaussian velocities,
// dt = t_c(3 v_rms) / k (allow_dt_above_limit: k may put dt above the engine's limit), spec.skin_fraction.
[[nodiscard]] dem::System make_gas(const GasSpec& spec);

struct ElasticResult {
  double max_drift = 0.0;       // max |E(t) - E(0)| / E(0) over the run
  double final_drift = 0.0;     // (E(end) - E(0)) / E(0)
  double collisions_per_particle = 0.0;  // estimated from kinetic theory over the run
  double dt = 0.0, sim_time = 0.0, wall_s = 0.0;
  double steps = 0.0;
};

// Runs `free_times` kinetic-theory mean free times (t_free = sqrt(pi) d / (24 phi g0 sqrt T)).
[[nodiscard]] ElasticResult elastic_drift(const GasSpec& spec, double free_times);

struct CoolingResult {
  double slope = 0.0;         // least-squares slope of 1/sqrt(T) against t over the fit window
  double slope_haff = 0.0;    // Haff's K/2 (e_eff, g0 of eq. 3.6)
  double slope_ratio = 0.0;   // measured d(1/sqrt T)/dt over Haff's K/2
  double z_measured = 0.0;    // time-mean p / (rho_s phi T) over the fit window
  double z_kinetic = 0.0;     // 1 + 2 (1 + e_p) phi g0
  double contact_fraction = 0.0;  // mean contacts per particle, 2 (pairs in contact) / N
  double t_end_over_t0 = 0.0;
  double dt = 0.0, sim_time = 0.0, steps = 0.0;
  double wall_s = 0.0;  // wall time of the DEM steps (sampling excluded, scaled to all steps) [s]
};

// Cools until Haff's law predicts T/T0 = t_end_ratio (T0 at the start of the run); drops the
// first `transient` (fraction of the run) while the pair structure forms, then fits.
[[nodiscard]] CoolingResult haff_cooling(const GasSpec& spec, double t_end_ratio, double transient = 0.15);

// Mean over n_seeds initial states (seeds spec.seed, spec.seed + 1, ...); wall_s and
// sim_time are sums, slope_ratio_sem the standard error of the mean slope ratio.
struct CoolingMean {
  CoolingResult mean;
  double slope_ratio_sem = 0.0;
};
[[nodiscard]] CoolingMean haff_cooling_mean(const GasSpec& spec, double t_end_ratio, int n_seeds);

}  // namespace cgcm::accuracy
