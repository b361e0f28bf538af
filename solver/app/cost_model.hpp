#pragma once
// The wall-time model behind `cgcm info`'s cost estimate and the profile plan, calibrated on
// measured runs (bench/cost_model/calibrate.py fits it to the `cost` entries a profile's
// index.json copies from each run's summary.json, and prints the block below):
//
//   wall = overhead (steps N t_dem(phi, cohesion) + (steps / n_c) (N t_couple + cells t_gas))
//
//   t_dem    seconds per particle-step of the DEM: linear in <phi> through the calibration
//            runs at phi = 0.1 and 0.3 (never below the phi = 0.1 value), times
//            cohesion_factor when cohesion is on;
//   t_couple seconds per particle per gas step of mapping + interpolation;
//   t_gas    seconds per gas cell per gas step of the gas solve;
//   overhead wall time over the summed split (snapshots, checkpoints, set-up).
//
// What the model cannot know: how the flow organises itself. A small <phi> = 0.3 box that
// slugs (Z ~ 2-4) runs about twice as slowly per particle-step as a fluidized one (Z ~ 0.2),
// and a cohesive run that agglomerates slower still; the calibration runs are the quick
// profile's, so the estimate is a quick-profile-like state.

#include <string>

namespace cgcm::app {

struct CostModel {
  // bench/cost_model/calibrate.py bench/cost_model/quick_segments/index.json: 0.5 tau_p^St of
  // each quick-profile run from its final state (bench/cost_model/measure.py), CPU-timed, on
  // the 2-core development machine of 2026-12-18 (the day's build, bit for bit the quick
  // reference), in one session with the validation segments of workstation_segments;
  // ctest reproduce.cost_model_calibration keeps this block equal to what those data give.
  double t_dem_phi_lo = 1.4e-08;
  double t_dem_phi_hi = 4.32e-08;
  double cohesion_factor = 2.85;
  double t_couple = 1.35e-07;
  double t_gas = 2.4e-07;
  double overhead = 1.01;
  // What the model cannot know, measured on data it was not fitted to
  // (bench/cost_model/workstation_segments, 24 d boxes at <phi> = 0.3, 32 k particles):
  // measured / estimated CPU time of a suspension (Fr19_phi0.3) and the largest of two slugs
  // (Fr65_phi0.3 1.51, Fr799_phi0.3 1.67). Printed with the estimate.
  double dense_suspension = 0.62;
  double dense_slug = 1.67;
};

struct CostInputs {
  double particles = 0.0, steps = 0.0, phi = 0.0;
  bool cohesion = false, gas = false;
  double dem_steps_per_gas_step = 1.0, gas_cells = 0.0;
};

struct CostEstimate {
  double dem_s = 0.0, coupling_s = 0.0, gas_s = 0.0;  // before the overhead factor
  double wall_s = 0.0;
  double dem_particle_steps_per_s = 0.0;  // 1 / t_dem at this phi
};

[[nodiscard]] CostEstimate estimate_cost(const CostInputs& in, const CostModel& m = {});
// "calibrated on the quick profile's runs (...): t_dem(phi) = ..." for cgcm info.
[[nodiscard]] std::string cost_model_basis(const CostModel& m = {});

}  // namespace cgcm::app
