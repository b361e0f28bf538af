#pragma once
// What a scene will simulate and what it will cost: the characteristic quantities of
// Table 1 for its particles and gas, the contact and time-step limits, particle and cell
// counts, and an estimate of the run's wall time. Printed by `cgcm info SCENE`.

#include <nlohmann/json.hpp>
#include <string>

#include "solver/scene/scene.hpp"

namespace cgcm::app {

// Single-core DEM throughput used for the cost estimate [particle-steps/s]: the
// bench/dem_granular_gas figure for a frictional granular gas at phi = 0.3 on the
// development machine (see solver/dem/README.md); real runs print their own.
inline constexpr double kEstimatedParticleStepsPerSecond = 1.0e6;

[[nodiscard]] nlohmann::json scene_info_json(const scene::Scene& s);
[[nodiscard]] std::string scene_info_text(const scene::Scene& s);

}  // namespace cgcm::app
