#include "solver/app/run_driver.hpp"

#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <unistd.h>

#include "solver/app/run_steps.hpp"
#include "solver/app/run_summary.hpp"
#include "solver/dem/diverged.hpp"
#include "solver/dem/shear.hpp"
#include "solver/io/run_files.hpp"
#include "solver/io/run_output.hpp"
#include "solver/simulation/gas_checkpoint.hpp"
#include "solver/simulation/run_start.hpp"
#include "solver/simulation/system_builder.hpp"

namespace cgcm::app {

namespace {

// The serial run's outputs (io::RunOutput): HDF5 and VTK snapshots, the checkpoint.
// Snapshots are written atomically (tmp + rename) but not fsync'ed (that costs ~0.5 s each
// here); the final checkpoint is.
class SerialRecorder final : public Recorder {
 public:
  SerialRecorder(const scene::Scene& scene, simulation::Simulation& sim, const io::RunInfo& info,
                 const std::filesystem::path& dir, bool force)
      : scene_(scene), sim_(sim), out_(dir, info, {scene.run.vtk, scene.run.hdf5, force, /*durable=*/false}) {}

  void resumed_at(double time) override {
    out_.resume_at(time);
    last_ = {true, sim_.dem().time(), sim_.dem().steps()};
  }
  void snapshot(const std::vector<dem::PairForce>& pairs, nlohmann::json& summary) override {
    const auto t0 = std::chrono::steady_clock::now();
    const dem::System& sys = sim_.dem();
    if (scene_.shear.rate != 0.0)
      summary["shear"]["series"].push_back(shear_entry(io::make_shear_record(sys, pairs), sys.time(), sys.steps()));
    if (sim_.has_gas()) {
      const auto g = sim_.gas_output();
      const io::CellGrid grid{g.n, {0.0, 0.0, 0.0}, {g.h, g.h, g.h}};
      out_.snapshot(sys, pairs, &grid, gas_fields(g));
    } else {
      out_.snapshot(sys, pairs);
    }
    output_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++snapshots_;
    checkpoint(false);
  }
  void checkpoint(bool durable) override {
    const auto t0 = std::chrono::steady_clock::now();
    std::optional<io::Checkpoint::Gas> gas;
    if (const auto* g = sim_.gas()) gas = simulation::gas_checkpoint(g->save_state());
    out_.checkpoint(sim_.dem(), std::move(gas), durable);
    last_ = {true, sim_.dem().time(), sim_.dem().steps()};
    output_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

 private:
  const scene::Scene& scene_;
  simulation::Simulation& sim_;
  io::RunOutput out_;
};

struct Outcome {
  std::string status = "finished", error;
};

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
  std::optional<SerialRecorder> rec;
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
    const BoxMeter meter{[&sim](const std::vector<dem::PairForce>& pairs) {
                           return dem::stress_tensor(sim.dem().particles(), pairs, sim.dem().box()).shear_stress();
                         },
                         [&sim] { return dem::particle_mass(sim.dem().particles()); }};
    outcome.status = step_loop(scene, sim, *rec, summary, options, interrupted, meter);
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
  summary["output_s"] = rec ? rec->output_seconds() : 0.0;
  try {
    io::write_text(dir / "summary.json", summary.dump(2) + "\n");
  } catch (const std::exception& e) {
    summary["status"] = "failed";
    summary["error"] = (outcome.error.empty() ? "" : outcome.error + "; then ") + "summary.json not written: " + e.what();
  }
  return summary;
}

}  // namespace cgcm::app
