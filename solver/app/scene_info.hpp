#pragma once
// What a scene will simulate and what it will cost: the characteristic quantities of
// Table 1 for its particles and gas, the contact and time-step limits, particle and cell
// counts, and an estimate of the run's wall time. Printed by `cgcm info SCENE`.

#include <nlohmann/json.hpp>
#include <string>

#include "solver/scene/scene.hpp"

namespace cgcm::app {

// Single-core DEM throughput used for the cost estimate [particle-steps/s]: the
// bench/dem_granular_gas figure for a frictional granular gas at phi = 0.3, N ~ 1e5, on
// the development machine (1.0e7, solver/dem/README.md); real runs print their own.
inline constexpr double kEstimatedParticleStepsPerSecond = 1.0e7;
// Wall-time factor of the gas coupling at the default 50 DEM steps per gas step: DEM was
// 60 % of a 24 x 24 x 96 d fluidization run (mapping + interpolation 38 %, gas solve 2 %).
inline constexpr double kGasCouplingCostFactor = 1.0 / 0.6;

[[nodiscard]] nlohmann::json scene_info_json(const scene::Scene& s);
[[nodiscard]] std::string scene_info_text(const scene::Scene& s);

}  // namespace cgcm::app
