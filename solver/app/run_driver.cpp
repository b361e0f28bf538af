#include "solver/app/run_driver.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <unistd.h>

#include "solver/app/progress_line.hpp"
#include "solver/app/run_summary.hpp"
#include "solver/dem/diverged.hpp"
#include "solver/io/run_files.hpp"
#include "solver/io/run_output.hpp"
#include "solver/simulation/gas_checkpoint.hpp"
#include "solver/simulation/run_start.hpp"
#include "solver/simulation/system_builder.hpp"

namespace cgcm::app {

namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int /*signal*/) { g_interrupted.store(true); }

// Restores the previous SIGINT/SIGTERM handlers when the run ends.
class InterruptGuard {
 public:
  InterruptGuard() {
    g_interrupted.store(false);
    previous_int_ = std::signal(SIGINT, on_interrupt);
    previous_term_ = std::signal(SIGTERM, on_interrupt);
  }
  ~InterruptGuard() {
    std::signal(SIGINT, previous_int_);
    std::signal(SIGTERM, previous_term_);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  void (*previous_int_)(int) = SIG_DFL;
  void (*previous_term_)(int) = SIG_DFL;
};

// DIR/scene.toml: the effective scene (runs the same simulation with `cgcm run`), with a
// header saying where it came from; DIR/scene.original.toml: the file as given.
void write_scene_files(const std::filesystem::path& dir, const scene::Scene& scene) {
  std::string header = "# The scene of this run as it ran: " + scene.file.string();
  if (!scene.overrides.empty()) {
    header += " with";
    for (const auto& o : scene.overrides) header += " --set " + o;
  }
  header += "\n# (that file as given: scene.original.toml). `cgcm run` on this file runs the same simulation.\n";
  io::write_text(dir / "scene.toml", header + scene.text);
  io::write_text(dir / "scene.original.toml", scene.original_text);
}

// Warnings said before the run starts, also kept in the summary: a particle file taken as
// given whose overlaps store more energy than the time step resolves, deprecated keys.
void warn(nlohmann::json& summary, const scene::Scene& scene, const simulation::Simulation& sim, bool resumed) {
  if (const std::string w = resumed ? "" : simulation::overlap_warning(scene, sim.dem()); !w.empty()) {
    std::cerr << "cgcm: warning: " << w << "\n";
    summary["warnings"].push_back(w);
  }
  for (const std::string& d : scene.deprecations) {
    std::cerr << "cgcm: note: " << d << "\n";
    summary["warnings"].push_back(d);
  }
}

// What a run writes while it steps: snapshots (HDF5, VTK) with a checkpoint each, so a run
// killed outright (no Ctrl-C, e.g. a cluster's wall-time limit) resumes from its last
// snapshot; and the final checkpoint (fsync'ed). Snapshots are written atomically (tmp +
// rename) but not fsync'ed (that costs ~0.5 s each here).
class Recorder {
 public:
  Recorder(const scene::Scene& scene, simulation::Simulation& sim, const io::RunInfo& info,
           const std::filesystem::path& dir, bool force)
      : scene_(scene), sim_(sim), out_(dir, info, {scene.run.vtk, scene.run.hdf5, force, /*durable=*/false}) {}

  void resumed_at(double time) {
    out_.resume_at(time);
    last_ = {true, sim_.dem().time(), sim_.dem().steps()};
  }
  void snapshot(const std::vector<dem::PairForce>& pairs, nlohmann::json& summary) {
    const dem::System& sys = sim_.dem();
    if (scene_.shear.rate != 0.0)
      summary["shear"]["series"].push_back(shear_entry(io::make_shear_record(sys, pairs), sys.time(), sys.steps()));
    if (sim_.has_gas()) {
      const auto g = sim_.gas_output();
      const io::CellGrid grid{g.n, {0.0, 0.0, 0.0}, {g.h, g.h, g.h}};
      const std::vector<io::FieldView> fields = {
          {"phi", "1", 1, g.phi}, {"u_g", "m/s", 3, g.u_g}, {"p_g", "Pa", 1, g.p_g}};
      out_.snapshot(sys, pairs, &grid, fields);
    } else {
      out_.snapshot(sys, pairs);
    }
    ++snapshots_;
    checkpoint(false);
  }
  // DEM state, contact history and (with gas) the gas state, for a bit-exact --resume.
  void checkpoint(bool durable) {
    std::optional<io::Checkpoint::Gas> gas;
    if (const auto* g = sim_.gas()) gas = simulation::gas_checkpoint(g->save_state());
    out_.checkpoint(sim_.dem(), std::move(gas), durable);
    last_ = {true, sim_.dem().time(), sim_.dem().steps()};
  }
  [[nodiscard]] const LastCheckpoint& last() const noexcept { return last_; }
  [[nodiscard]] std::size_t snapshots() const noexcept { return snapshots_; }

 private:
  const scene::Scene& scene_;
  simulation::Simulation& sim_;
  io::RunOutput out_;
  LastCheckpoint last_;
  std::size_t snapshots_ = 0;
};

struct Outcome {
  std::string status = "finished", error;
};

// The step loop: advance to the end of the run (or max_steps, or Ctrl-C), a snapshot at
// every snapshot_interval of simulated time; the first snapshot time follows the current
// time, so a resumed run continues the cadence.
std::string step_loop(const scene::Scene& scene, simulation::Simulation& sim, Recorder& rec, nlohmann::json& summary,
                      const RunOptions& options) {
  dem::System& sys = sim.dem();
  ProgressLine progress(options.progress && ::isatty(STDERR_FILENO) != 0);
  const double dt = sim.advance_time();  // one DEM step, or one coupling interval with gas
  const double t_end = scene.run.duration;
  const double interval = scene.run.snapshot_interval > 0.0 ? scene.run.snapshot_interval : t_end;
  double next_snapshot = interval * (std::floor(sys.time() / interval + 0.5 * dt / interval) + 1.0);
  const std::uint64_t step_start = sys.steps();
  const double n = static_cast<double>(sys.particles().n_owned);
  std::vector<dem::PairForce> pairs;
  std::string status = "finished";
  while (sys.time() < t_end - 0.5 * dt && sys.steps() - step_start < options.max_steps) {
    if (g_interrupted.load()) {
      status = "interrupted";
      break;
    }
    if (sys.time() + dt >= next_snapshot - 0.5 * dt) {
      sim.advance(&pairs);
      rec.snapshot(pairs, summary);
      next_snapshot += interval;
    } else {
      sim.advance();
    }
    progress.update(sys.time(), t_end, n * static_cast<double>(sys.steps() - step_start));
  }
  progress.finish();
  if (status == "finished" && sys.time() < t_end - 0.5 * dt) status = "stopped";
  return status;
}

}  // namespace

nlohmann::json run_scene(const scene::Scene& scene, const RunOptions& options) {
  const std::filesystem::path dir =
      options.out_dir.empty() ? std::filesystem::path("runs") / scene.name : options.out_dir;
  // 1. open: the simulation and its identity; throws before anything is written
  simulation::Start start = simulation::open_run(scene, {dir, options.force, options.resume, options.start_from});
  simulation::Simulation& sim = *start.simulation;
  nlohmann::json summary = summary_start(scene, sim, start.info, options.resume);
  warn(summary, scene, sim, options.resume);
  if (!start.info.started_from.empty()) summary["started_from"] = nlohmann::json::parse(start.info.started_from);

  // 2. step, writing as it goes. diverged: the physics (state non-finite or exploding);
  // failed: anything else (a write error, a bad path, no memory). Neither writes a
  // checkpoint of a state that may be half-updated: the last one written stays the resume point.
  InterruptGuard guard;
  Outcome outcome;
  std::optional<Recorder> rec;
  LastCheckpoint last;
  if (options.resume) last = {true, sim.dem().time(), sim.dem().steps()};
  const auto wall_start = std::chrono::steady_clock::now();
  const std::uint64_t step_start = sim.dem().steps();
  try {
    if (options.force && !options.resume) io::remove_previous_run(dir);
    std::filesystem::create_directories(dir / "hdf5");
    write_scene_files(dir, scene);
    rec.emplace(scene, sim, start.info, dir, options.force);
    if (options.resume) rec->resumed_at(sim.dem().time());
    outcome.status = step_loop(scene, sim, *rec, summary, options);
    rec->checkpoint(true);
  } catch (const dem::DivergedError& e) {
    outcome = {"diverged", e.what()};
  } catch (const std::exception& e) {
    outcome = {"failed", e.what()};
  }
  if (rec) last = rec->last();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  // 3. finish: summary.json, written last (its presence means the run ended)
  summary["status"] = outcome.status;
  if (!outcome.error.empty()) summary["error"] = outcome.error;
  summary["snapshots"] = rec ? rec->snapshots() : 0;
  summary_finish(summary, sim, dir, last, wall, sim.dem().steps() - step_start);
  try {
    io::write_text(dir / "summary.json", summary.dump(2) + "\n");
  } catch (const std::exception& e) {
    summary["status"] = "failed";
    summary["error"] = (outcome.error.empty() ? "" : outcome.error + "; then ") + "summary.json not written: " + e.what();
  }
  return summary;
}

}  // namespace cgcm::app
