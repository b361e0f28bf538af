#pragma once
// One `cgcm run`: a validated scene stepped to its end with snapshots (VTK for ParaView,
// HDF5 for the analysis), a checkpoint at the end or on Ctrl-C, and a JSON summary
// (scene hash, version, steps, wall time, throughput, energy and momentum budgets).
//
// Output directory layout:
//   scene.toml          the effective scene: --set overrides applied; `cgcm run` on it runs the same simulation
//   scene.original.toml the scene file as given
//   particles.pvd       open this in ParaView (the series of vtk/particles_<step>.vtp)
//   vtk/                VTK data files
//   hdf5/               snapshot_<step>.h5 (layout: solver/io/README.md)
//   checkpoint.h5       the state at the end (or at Ctrl-C)
//   summary.json        written last: its presence means the run finished

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "solver/scene/scene.hpp"

namespace cgcm::app {

struct RunOptions {
  std::filesystem::path out_dir;         // empty: runs/<scene name>
  bool force = false;                    // replace the files of an earlier run in out_dir
  bool progress = true;                  // the live progress line (only on a terminal anyway)
  std::uint64_t max_steps = UINT64_MAX;  // stop early (status "stopped"), e.g. to test restarts
  // Continue the run in out_dir from its checkpoint (written at the end, on Ctrl-C and with
  // every snapshot, so also after a run was killed), bit for bit (dem::System::restore). The
  // scene must simulate the same physics (scene::same_physics: only the name, the run length
  // and the output cadence may differ). Snapshots after the checkpoint time are replaced.
  bool resume = false;
  // Begin a new run from another run's state (a run directory or a checkpoint file): its
  // particles, velocities, spins, tangential histories and (same gas grid) gas state,
  // stepped on with this scene's physics, e.g. cohesion switched on after a non-cohesive
  // warm-up. The box and the particles' sizes and density must match; the clock starts at
  // 0; summary.json "started_from" names the run, its time and step, and every changed key.
  std::filesystem::path start_from{};
  // A run over several processes: after each snapshot, move the cut planes along the axis with
  // the most processes when the particles per process exceed parallel::kRebalanceThreshold
  // (1.3) x their mean (parallel::rebalance). No effect on a serial run.
  bool balance = true;
};

// Runs the scene. Throws (before writing anything) for an out_dir holding another run
// without `force`, and SceneError for an impossible scene. Returns the summary (also
// written as summary.json); its "status" is
//   "finished"     the run reached its duration (checkpoint of the end state written),
//   "stopped"      max_steps reached (checkpoint written),
//   "interrupted"  Ctrl-C or SIGTERM (checkpoint written),
//   "diverged"     the state became non-finite or exploded (dem::DivergedError),
//   "failed"       any other error: a write error (disk full, file-size limit, HDF5 or VTK),
//                  a bad path, no memory.
// With "diverged" and "failed", "error" holds the message and no checkpoint of the state at
// the error is written: every earlier snapshot and the checkpoint written with the last one
// stay readable, and "outputs"/"checkpoint" name that checkpoint (time, step) to --resume from.
nlohmann::json run_scene(const scene::Scene& scene, const RunOptions& options);

}  // namespace cgcm::app
