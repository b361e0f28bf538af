#pragma once
// Granular-gas runs for the accuracy sweeps: a frictionless monodisperse gas
// (d = 75 um, rho_s = 1500, nu = 0.42) in a periodic cube, started from a jittered lattice
// (dem::granular_gas), with dt = t_c(3 v_rms) / k.
//   * elastic (e_p = 1): drift of the total energy, kinetic + Hertz elastic
//     U = (8/15) Y* sqrt(r*) delta^{5/2} (the potential of eq. 2.3's elastic part)
//   * inelastic homogeneous cooling against Haff's law:
//       d(1/sqrt T)/dt = K/2,  K = 8 phi g0 (1 - e_p^2) / (sqrt(pi) d),  g0 of eq. (3.6),
//     and the pressure p = (1/3V) [sum m |v - <v>|^2 + sum_pairs r_ij . f_ij] (eq. 2.15's
//     kinetic + contact parts) as Z = p / (rho_s phi T) against kinetic theory
//     Z_KT = 1 + 2 (1 + e_p) phi g0 (eq. 3.28 without cohesion).
#include <cstddef>

#include "solver/dem/system.hpp"

namespace cgcm::accuracy {

// g0 of eq. (3.6) with Table 2's phi_c and alpha_g0 (closures::radial_distribution).
[[nodiscard]] double g0_eq_3_6(double phi);

struct GasSpec {
  std::size_t n_side = 10;   // n_side^3 particles
  double phi = 0.1;
  double youngs = 1e6;       // Y [Pa]
  double restitution = 0.9;  // e_p
  double v_rms = 0.2;        // initial 3D rms speed [m/s]
  double k = 25.0;           // dt = t_c(3 v_rms) / k
  double skin_fraction = 0.3;
  unsigned seed = 42;
};

// The frictionless granular gas of a spec: jittered lattice, Gaussian velocities,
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
  double slope_ratio = 0.0;   // measured d(1/sqrt T)/dt over Haff's K/2
  double z_measured = 0.0;    // time-mean p / (rho_s phi T) over the fit window
  double z_kinetic = 0.0;     // 1 + 2 (1 + e_p) phi g0
  double contact_fraction = 0.0;  // mean contacts per particle, 2 (pairs in contact) / N
  double t_end_over_t0 = 0.0;
  double dt = 0.0, sim_time = 0.0, steps = 0.0;
  double wall_s = 0.0;  // wall time of the DEM steps (sampling excluded, scaled to all steps) [s]
};

// Cools until Haff's law predicts T/T0 = t_end_ratio; fits after the first `transient`.
[[nodiscard]] CoolingResult haff_cooling(const GasSpec& spec, double t_end_ratio, double transient = 0.15);

// Mean over n_seeds initial states (seeds spec.seed, spec.seed + 1, ...); wall_s and
// sim_time are sums, slope_ratio_sem the standard error of the mean slope ratio.
struct CoolingMean {
  CoolingResult mean;
  double slope_ratio_sem = 0.0;
};
[[nodiscard]] CoolingMean haff_cooling_mean(const GasSpec& spec, double t_end_ratio, int n_seeds);

}  // namespace cgcm::accuracy
