#pragma once
// How a run begins: the simulation to step and the identity its files carry. A new run from
// the scene's initial state, a run continued from its own checkpoint (--resume, bit for bit),
// or a new run from another run's state (--start-from a checkpoint or a snapshot, with this
// scene's physics). Everything is checked here, before a file is touched.
#include <filesystem>
#include <memory>

#include "solver/io/run_info.hpp"
#include "solver/scene/scene.hpp"
#include "solver/simulation/simulation.hpp"

namespace cgcm::simulation {

struct StartRequest {
  std::filesystem::path dir;  // the run directory
  bool force = false;         // an earlier run in dir may be replaced
  // Continue the run in dir from its checkpoint; the scene must simulate the same physics
  // (scene::same_physics: only the name, the run length and the output cadence may differ).
  bool resume = false;
  // Begin from another run's state: a run directory or checkpoint (particles, spins,
  // tangential histories and, same gas grid, the gas) or a snapshot (particles at that
  // time, springs from zero, fresh gas). The box and the particles' sizes and density
  // must match; the clock starts at 0; the record names the run, its time and step, and
  // every changed scene key.
  std::filesystem::path start_from{};
};

struct Start {
  std::unique_ptr<Simulation> simulation;
  io::RunInfo info;
};

// Throws std::runtime_error (nothing written) for a directory holding another run without
// `force`, a --resume without a checkpoint or with other physics, --resume together with
// --start-from, or a start state whose particles or box differ; SceneError for a scene
// that cannot be built.
[[nodiscard]] Start open_run(const scene::Scene& scene, const StartRequest& request);

// open_run's checks and the identity of the run, without building it: a run over several
// processes (app/distributed_run) builds its own parts. A --resume reads the checkpoint on
// the calling process. --start-from is refused (not available over several processes yet).
[[nodiscard]] io::RunInfo run_identity(const scene::Scene& scene, const StartRequest& request);

}  // namespace cgcm::simulation
