#pragma once
// What a `cgcm run` does while it steps, shared by the serial driver (run_driver.cpp) and the
// one over several processes (distributed_run.cpp): the recorder of its outputs, Ctrl-C
// handling and the step loop.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "solver/app/run_driver.hpp"
#include "solver/app/run_summary.hpp"
#include "solver/dem/pair_force.hpp"
#include "solver/io/cell_fields.hpp"
#include "solver/simulation/simulation.hpp"

namespace cgcm::app {

// Snapshots (with a checkpoint each, so a run killed outright resumes from its last
// snapshot) and the final checkpoint.
class Recorder {
 public:
  virtual ~Recorder() = default;
  // A run resumed from a checkpoint at `time` (later snapshots are rewritten as it gets there).
  virtual void resumed_at(double time) = 0;
  // A snapshot of the state right after Simulation::advance(&pairs), then a checkpoint.
  virtual void snapshot(const std::vector<dem::PairForce>& pairs, nlohmann::json& summary) = 0;
  // The DEM state, contact history and (with gas) the gas state, for --resume.
  virtual void checkpoint(bool durable) = 0;
  [[nodiscard]] const LastCheckpoint& last() const noexcept { return last_; }
  [[nodiscard]] std::size_t snapshots() const noexcept { return snapshots_; }
  // Wall seconds spent writing snapshots and checkpoints (summary.json "output_s").
  [[nodiscard]] double output_seconds() const noexcept { return output_s_; }

 protected:
  LastCheckpoint last_;
  std::size_t snapshots_ = 0;
  double output_s_ = 0.0;
};

// The gas fields of a snapshot (its .vti or .pvti pieces and its HDF5 /gas group alike):
// names, units and components, as views of g's arrays (the whole grid or a block).
[[nodiscard]] std::vector<io::FieldView> gas_fields(const simulation::Simulation::GasOutput& g);

// SIGINT / SIGTERM set a flag (interrupted()) while a guard lives; the previous handlers
// come back when it ends.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};
[[nodiscard]] bool interrupted() noexcept;

// DIR/scene.toml: the effective scene (runs the same simulation with `cgcm run`), with a
// header saying where it came from; DIR/scene.original.toml: the file as given.
void write_scene_files(const std::filesystem::path& dir, const scene::Scene& scene);
// Warnings said before the run starts (stderr), also kept in the summary: a particle file
// taken as given whose overlaps store more energy than the time step resolves, deprecated keys.
void warn(nlohmann::json& summary, const scene::Scene& scene, const simulation::Simulation& sim, bool resumed);

// What a stress-controlled sheared run measures of the whole box (over every process of a
// decomposed run, the same value on each): tau = -sigma_xz from a recorded step's pairs
// (eq. 2.15), and the particles' total mass [kg].
struct BoxMeter {
  std::function<double(const std::vector<dem::PairForce>&)> shear_stress;
  std::function<double()> particle_mass;
};

// Advance to the end of the run (or max_steps, or `stop()` true), a snapshot at every
// snapshot_interval of simulated time; the first snapshot time follows the current time, so
// a resumed run continues the cadence. Returns "finished", "stopped" or "interrupted".
// `stop` is asked before every advance (a decomposed run: the processes' flags reduced, so
// that they all stop at the same advance). A stress-controlled scene ([shear] stress) moves
// the images' speed every control_interval steps (dem::ShearStressControl, from `meter`),
// before that step's snapshot and checkpoint, so a resumed run continues bit for bit.
[[nodiscard]] std::string step_loop(const scene::Scene& scene, simulation::Simulation& sim, Recorder& rec,
                                    nlohmann::json& summary, const RunOptions& options, const std::function<bool()>& stop,
                                    const BoxMeter& meter);

}  // namespace cgcm::app
