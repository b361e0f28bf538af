#include "solver/app/cost_model.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace cgcm::app {

namespace {
constexpr double phi_lo = 0.1, phi_hi = 0.3;  // the calibration runs' <phi>

double t_dem(const CostModel& m, double phi, bool cohesion) {
  const double t =
      std::max(m.t_dem_phi_lo, m.t_dem_phi_lo + (m.t_dem_phi_hi - m.t_dem_phi_lo) * (phi - phi_lo) / (phi_hi - phi_lo));
  return cohesion ? t * m.cohesion_factor : t;
}
}  // namespace

CostEstimate estimate_cost(const CostInputs& in, const CostModel& m) {
  CostEstimate e;
  const double t = t_dem(m, in.phi, in.cohesion);
  e.dem_s = in.steps * in.particles * t;
  if (in.gas) {
    const double gas_steps = in.steps / std::max(1.0, in.dem_steps_per_gas_step);
    e.coupling_s = gas_steps * in.particles * m.t_couple;
    e.gas_s = gas_steps * in.gas_cells * m.t_gas;
  }
  e.wall_s = m.overhead * (e.dem_s + e.coupling_s + e.gas_s);
  e.dem_particle_steps_per_s = 1.0 / t;
  return e;
}

std::string cost_model_basis(const CostModel& m) {
  return fmt::format(
      "model calibrated on the quick profile's runs (bench/cost_model): DEM {:.3g} / {:.3g} particle-steps/s at "
      "phi = 0.1 / 0.3 (x {:.3g} slower with cohesion), mapping + interpolation {:.3g} s per particle per gas step, "
      "gas {:.3g} s per cell per gas step, x {:.3g} for output; at <phi> = 0.3 the flow state decides: a "
      "suspension took {:.2g}x, a slug up to {:.2g}x this estimate (24 d boxes; an agglomerating cohesive flow more)",
      1.0 / m.t_dem_phi_lo, 1.0 / m.t_dem_phi_hi, m.cohesion_factor, m.t_couple, m.t_gas, m.overhead,
      m.dense_suspension, m.dense_slug);
}

}  // namespace cgcm::app
