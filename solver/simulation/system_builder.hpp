#pragma once
// From a validated scene to a ready DEM system: materials, effect set, cohesion
// parameters (eqs. 2.10-2.12 solved for the scene's Y^S), initial particles.

#include <cstdint>
#include <string>

#include "solver/dem/system.hpp"
#include "solver/scene/scene.hpp"

namespace cgcm::simulation {

[[nodiscard]] dem::SystemConfig make_system_config(const scene::Scene& s);

// The system at t = 0. A random_dense start is grown from a dilute packing and relaxed
// (relax_overlaps below) at each growth stage; a file start with [initial] relax = true is
// relaxed once. Both then get the scene's velocities.
[[nodiscard]] dem::System build_system(const scene::Scene& s);

// The largest overlap of a system's listed pairs, and what its stored Hertz energy does:
// the relative speed at which the spring alone would launch the pair apart,
// sqrt(2 U / m*) with U = (8/15) Y* sqrt(r*) delta^{5/2}.
struct OverlapReport {
  double fraction = 0.0;        // delta / (r_i + r_j)
  double launch_speed = 0.0;    // [m/s]
  std::uint32_t id_i = 0, id_j = 0;
  // Heavy: more than 5 % of the contact distance, or a launch faster than the impact speed
  // the time step resolves (the pair would leave with an unresolved collision).
  [[nodiscard]] bool heavy(double max_impact_speed) const noexcept {
    return fraction > 0.05 || launch_speed > max_impact_speed;
  }
  [[nodiscard]] std::string describe(const scene::Scene& s) const;
};
[[nodiscard]] OverlapReport largest_overlap(const dem::System& sys);
// The warning for a particle file taken as given (no [initial] relax) whose largest overlap
// is heavy; empty otherwise. `cgcm run` and `cgcm info` print it.
[[nodiscard]] std::string overlap_warning(const scene::Scene& s, const dem::System& sys);

// Frictionless DEM steps (no gravity, cohesion or rotation) damped by FIRE until the largest
// overlap is below kRelaxTolerance of the contact distance.
// Returns the particles at rest, or throws SceneError (naming `what`) after max_steps.
inline constexpr double kRelaxTolerance = 0.005;
[[nodiscard]] dem::Particles relax_overlaps(const scene::Scene& s, dem::Particles p, std::size_t max_steps,
                                            const std::string& what);

}  // namespace cgcm::simulation
