#pragma once
// A scene's initial particles over a domain decomposition: built once, on rank 0 only
// (simulation::build_system: the serial run's state, relaxations included), and sent to the
// processes that own them, so the other processes never hold more than their own. Memory at
// start-up: O(N) on rank 0 alone, O(N / P) on the others (a 30 M particle paper run would
// need ~7 GB on every process if each built the whole state).
#include "solver/dem/particles.hpp"
#include "solver/parallel/decomposition.hpp"
#include "solver/scene/scene.hpp"

namespace cgcm::parallel {

// This process's particles of the scene's initial state, every field bit for bit the serial
// build's, in the serial order (what keep_owned leaves of the whole list). Collective over
// dec.comm(); a scene that cannot be built throws scene::SceneError on every process, with
// rank 0's message.
[[nodiscard]] dem::Particles initial_particles(const scene::Scene& scene, const Decomposition& dec);

// The owned particles of `all` (read on rank 0 only; ignored elsewhere) sent to the processes
// whose subdomains hold their positions (wrapped into the box first), in their order in `all`.
[[nodiscard]] dem::Particles scatter_owned(const dem::Particles& all, const Decomposition& dec,
                                           const dem::PeriodicBox& box);

}  // namespace cgcm::parallel
