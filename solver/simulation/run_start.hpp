#pragma once
// How a run begins: the simulation to step and the identity its files carry. A new run from
// the scene's initial state, a run continued from its own checkpoint (--resume, bit for bit),
// or a new run from another run's state (--start-from a checkpoint or a snapshot, with this
// scene's physics). Everything is checked here, before a file is touched.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "solver/dem/particles.hpp"
#include "solver/gas/gas_solver.hpp"
#include "solver/io/checkpoint.hpp"
#include "solver/io/run_info.hpp"
#include "solver/io/snapshot.hpp"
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
// the calling process, a --start-from only the header of the file it starts from.
[[nodiscard]] io::RunInfo run_identity(const scene::Scene& scene, const StartRequest& request);

// The parts of a --start-from, shared by the serial run (open_run) and the run over several
// processes, which reads only its part of the file (parallel::read_checkpoint).
struct StartFrom {
  std::filesystem::path file;  // the checkpoint or snapshot started from
  bool snapshot = false;
  bool carry_gas = false;      // a checkpoint of a run coupling the same gas grid
  // The other run's shear rate [1/s]; nullopt when it was stress-controlled: its rate at the
  // checkpoint is then its images' speed (adopt_particles reads it from the particles).
  std::optional<double> other_rate;
  std::string record;          // JSON: io::RunInfo::started_from
};
// Checks the file's header against the scene (the same box and particles; a snapshot only
// between unsheared runs) and makes the record; reads no particle. std::runtime_error naming
// the file and keys, nothing written.
[[nodiscard]] StartFrom resolve_start_from(const scene::Scene& scene, const std::filesystem::path& from);
// A snapshot's particles with the scene's density.
[[nodiscard]] dem::Particles snapshot_particles(const io::Snapshot& snapshot, const scene::Scene& scene);
// The other run's owned particles made this scene's start: no ghosts, no external force (the
// coupling sets it), and across a change of shear rate the peculiar velocities kept under the
// new streaming profile.
void adopt_particles(dem::Particles& p, const scene::Scene& scene, const StartFrom& from);
// A checkpoint's gas state with the clock set back to 0 (nullopt: the file has none).
[[nodiscard]] std::optional<gas::GasState> started_gas(const io::Checkpoint& checkpoint);

}  // namespace cgcm::simulation
