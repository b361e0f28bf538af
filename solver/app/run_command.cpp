#include "solver/app/run_command.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>

#include "solver/app/mpi_launch.hpp"
#include <nlohmann/json.hpp>
#include "solver/app/distributed_run.hpp"
#include "solver/app/run_driver.hpp"
#include "solver/scene/scene_reader.hpp"

namespace cgcm::app {

void register_run_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("run", "Run a scene: VTK snapshots for ParaView, HDF5 snapshots, checkpoint, summary.json");
  struct Args {
    std::string scene;
    std::string out;
    std::vector<std::string> overrides;
    bool force = false, quiet = false, resume = false, no_balance = false;
    std::uint64_t max_steps = UINT64_MAX;
    std::string start_from;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("scene", a->scene, "scene file (TOML)")->required();
  cmd->add_option("--out", a->out, "output directory (default runs/<scene name>)");
  cmd->add_option("--set", a->overrides, "override a scene key: table.key=value (repeatable; recorded in the outputs)");
  cmd->add_flag("--force", a->force, "replace an earlier run's files in the output directory");
  cmd->add_flag("--resume", a->resume, "continue the run in the output directory from its checkpoint (bit for bit)");
  cmd->add_flag("--quiet", a->quiet, "no progress line");
  cmd->add_option("--max-steps", a->max_steps, "stop after this many steps (checkpoint written)");
  cmd->add_flag("--no-balance", a->no_balance,
                "several processes: keep the cut planes where they start (by default they move along the axis with "
                "the most processes when a process holds more than 1.3 x the mean particle count)");
  cmd->add_option("--start-from", a->start_from,
                  "begin from another run's state (RUN_DIR or checkpoint: its particles, histories and gas; or one "
                  "of its hdf5/snapshot_*.h5: the particles at that time, springs from zero, fresh gas), with this "
                  "scene's physics (e.g. cohesion on after a warm-up); the changes are recorded");
  cmd->callback([a] {
    const auto s = scene::read_scene(a->scene, a->overrides);
    const RunOptions options{a->out, a->force, !a->quiet, a->max_steps, a->resume, a->start_from, !a->no_balance};
    // Several processes (mpirun, srun): one run split over them; MPI is initialised only then,
    // so a serial run needs no MPI runtime.
    const Launch launch = mpi_launch();
    std::optional<MpiSession> mpi;
    if (launch.processes > 1) mpi.emplace();
    const bool root = launch.rank == 0;
    // every exit below leaves MPI finalised (std::exit does not unwind); a bad start throws the
    // same error on every process, which only rank 0 reports
    const auto leave = [&mpi](int code) {
      mpi.reset();
      std::exit(code);
    };
    nlohmann::json summary;
    try {
      summary = mpi ? run_scene_distributed(s, options, MPI_COMM_WORLD) : run_scene(s, options);
    } catch (...) {
      if (!mpi) throw;
      mpi.reset();
      if (root) throw;
      std::exit(kExitBadInput);
    }
    const std::string status = summary["status"];
    if (root) {
      std::cout << "cgcm run: " << status << ": " << summary["steps"].get<std::uint64_t>() << " steps, "
                << summary["snapshots"].get<std::size_t>() << " snapshots, " << summary["wall_s"].get<double>()
                << " s wall, " << summary["particle_steps_per_s"].get<double>() << " particle-steps/s";
      if (mpi) std::cout << " on " << launch.processes << " processes";
      std::cout << "\n";
      if (const std::string pv = summary["outputs"]["paraview"]; !pv.empty()) std::cout << "  ParaView: " << pv << "\n";
    }
    const auto resume_point = [&] {
      return summary.contains("checkpoint")
                 ? fmt::format("; the last checkpoint ({}, t = {:g} s, step {}) resumes it with --resume",
                               summary["outputs"]["checkpoint"].get<std::string>(),
                               summary["checkpoint"]["time_s"].get<double>(),
                               summary["checkpoint"]["step"].get<std::uint64_t>())
                 : std::string("; no checkpoint was written");
    };
    // One write per line: under mpirun each << of the unbuffered stderr was a write of its
    // own, and the other stream's lines landed between them.
    if (status == "diverged") {
      if (root) std::cerr << "cgcm: error: the run diverged: " + summary["error"].get<std::string>() + resume_point() + "\n";
      leave(kExitDiverged);
    }
    if (status == "failed") {
      if (root) std::cerr << "cgcm: error: the run failed: " + summary["error"].get<std::string>() + resume_point() + "\n";
      leave(kExitFailed);
    }
    if (status == "interrupted") leave(kExitInterrupted);
  });
}

}  // namespace cgcm::app
