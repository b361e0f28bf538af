#pragma once
// Initial particles of a scene: random sequential addition, a dense random start to be
// relaxed by the DEM, a simple cubic lattice, or an explicit CSV list.

#include "solver/dem/particles.hpp"
#include "solver/scene/scene.hpp"

namespace cgcm::simulation {

// random_dense places the particles without overlap as if their diameters were scaled to
// reach this solid fraction; build_system() then grows them to full size.
inline constexpr double kDenseStartPhi = 0.25;

// Positions, radii and velocities (speed_rms: Maxwellian with zero total momentum).
// Throws SceneError when the insertion is impossible (naming how far it got).
[[nodiscard]] dem::Particles make_initial_particles(const scene::Scene& s);

// The particle list of kind = "file": CSV rows x,y,z,r[,vx,vy,vz] in SI units ('#'
// comments and one header line allowed). Throws SceneError naming file and line for a
// row that is not 4 or 7 finite numbers, a radius <= 0 or a centre outside the box
// [0, L) (a periodic box has one image of each particle), and for an empty list.
[[nodiscard]] dem::Particles read_particle_file(const scene::Scene& s);

// Maxwellian velocities of rms speed s.initial.speed_rms, total momentum removed
// (does nothing when speed_rms = 0). Deterministic in `seed`.
void draw_velocities(const scene::Scene& s, dem::Particles& p, std::uint64_t seed);

}  // namespace cgcm::simulation
