#pragma once
// From a validated scene to a ready DEM system: materials, effect set, cohesion
// parameters (eqs. 2.10-2.12 solved for the scene's Y^S), initial particles.

#include "solver/dem/system.hpp"
#include "solver/scene/scene.hpp"

namespace cgcm::scene {

[[nodiscard]] dem::SystemConfig make_system_config(const Scene& s);

// The system at t = 0. A random_dense start is relaxed first (speeds capped at
// 1 % of the scene's max_impact_speed until overlaps are below 1 % of the contact
// distance), then given the scene's random velocities.
[[nodiscard]] dem::System build_system(const Scene& s);

}  // namespace cgcm::scene
