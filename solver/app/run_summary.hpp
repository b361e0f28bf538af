#pragma once
// summary.json of `cgcm run`: what is known at the start (scene, identity, particles, dt,
// gas grid, initial energy and momentum budget) and what the run measured at its end
// (time, steps, wall time, throughput, final budget, the coupled step's cost split, the
// checkpoint to --resume from).
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "solver/io/run_info.hpp"
#include "solver/io/snapshot.hpp"
#include "solver/scene/scene.hpp"
#include "solver/simulation/simulation.hpp"

namespace cgcm::app {

// The last checkpoint known to be complete on disk (a --resume point).
struct LastCheckpoint {
  bool exists = false;
  double time = 0.0;
  std::uint64_t step = 0;
};

[[nodiscard]] nlohmann::json summary_start(const scene::Scene& scene, const simulation::Simulation& sim,
                                           const io::RunInfo& info, bool resumed);
// One entry of summary["shear"]["series"]: the whole-box T and stress of eqs. (2.15)-(2.16).
[[nodiscard]] nlohmann::json shear_entry(const io::ShearRecord& r, double time, std::uint64_t step);
void summary_finish(nlohmann::json& summary, const simulation::Simulation& sim, const std::filesystem::path& dir,
                    const LastCheckpoint& ck, double wall, std::uint64_t steps_run);

}  // namespace cgcm::app
