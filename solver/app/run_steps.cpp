#include "solver/app/run_steps.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "solver/app/progress_line.hpp"
#include "solver/dem/shear_control.hpp"
#include "solver/io/run_files.hpp"
#include "solver/simulation/system_builder.hpp"

namespace cgcm::app {

std::vector<io::FieldView> gas_fields(const simulation::Simulation::GasOutput& g) {
  return {{"phi", "1", 1, g.phi}, {"u_g", "m/s", 3, g.u_g}, {"p_g", "Pa", 1, g.p_g}};
}

namespace {
std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int /*signal*/) { g_interrupted.store(true); }
}  // namespace

InterruptGuard::InterruptGuard() {
  g_interrupted.store(false);
  previous_int_ = std::signal(SIGINT, on_interrupt);
  previous_term_ = std::signal(SIGTERM, on_interrupt);
}
InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, previous_int_);
  std::signal(SIGTERM, previous_term_);
}
bool interrupted() noexcept { return g_interrupted.load(); }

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

namespace {

// The plate of a stress-controlled scene: M = plate_mass x the particles' mass per area of
// the sliding face (shear_control.hpp).
std::optional<dem::ShearStressControl> shear_control(const scene::Scene& scene, const dem::System& sys,
                                                     const BoxMeter& meter) {
  if (!scene.shear.controlled()) return std::nullopt;
  const dem::PeriodicBox& box = sys.box();
  return dem::ShearStressControl{*scene.shear.stress,
                                 scene.shear.plate_mass * meter.particle_mass() / (box.length.x * box.length.y),
                                 scene.shear.control_interval};
}

// One control update from the measured tau. A rate beyond what the time step resolves ends
// the run with an error that says so (the checkpoint before it stays the resume point).
void steer(const dem::ShearStressControl& control, const scene::Scene& scene, dem::System& sys, double tau) {
  const double u = control.next_velocity(sys.particles().shear.velocity, tau, sys.dt());
  const double rate = sys.box().rate_of_image_speed(u);
  if (!(std::abs(rate) <= scene::resolved_shear_rate(scene)))
    throw std::runtime_error(fmt::format(
        "{}: [shear] stress = {:g} Pa drove the shear rate to {:g} 1/s at t = {:g} s (measured tau = {:g} Pa), beyond "
        "|rate| <= {:g} 1/s that [time_step] max_impact_speed = {:g} m/s resolves: raise max_impact_speed or lower "
        "the stress",
        scene.file.string(), control.stress, rate, sys.time(), tau, scene::resolved_shear_rate(scene),
        scene.time_step.max_impact_speed));
  sys.set_shear_velocity(u);
}

// Advances that surely take no snapshot and stay before the end and max_steps (`left`
// whole advances; a margin of two for the rounding of the clock), at most 64 so that Ctrl-C
// and the progress line are looked at often; 1 when that is not sure.
std::uint64_t quiet_advances(double time, double dt, double next_snapshot, double t_end, std::uint64_t left) {
  const double to_snapshot = std::floor((next_snapshot - 0.5 * dt - time) / dt) - 2.0;
  const double to_end = std::floor((t_end - 0.5 * dt - time) / dt) - 1.0;
  const double k = std::min({to_snapshot, to_end, 64.0, static_cast<double>(left)});
  return k >= 2.0 ? static_cast<std::uint64_t>(k) : 1;
}

}  // namespace

std::string step_loop(const scene::Scene& scene, simulation::Simulation& sim, Recorder& rec, nlohmann::json& summary,
                      const RunOptions& options, const std::function<bool()>& stop, const BoxMeter& meter) {
  const auto sys = [&sim]() -> const dem::System& { return sim.dem(); };  // a snapshot may re-split the run
  ProgressLine progress(options.progress && ::isatty(STDERR_FILENO) != 0);
  const double dt = sim.advance_time();  // one DEM step, or one coupling interval with gas
  const double t_end = scene.run.duration;
  const double interval = scene.run.snapshot_interval > 0.0 ? scene.run.snapshot_interval : t_end;
  double next_snapshot = interval * (std::floor(sys().time() / interval + 0.5 * dt / interval) + 1.0);
  const std::uint64_t step_start = sys().steps();
  const double n = static_cast<double>(sys().particles().n_owned);
  std::vector<dem::PairForce> pairs;
  const std::optional<dem::ShearStressControl> control = shear_control(scene, sys(), meter);
  std::string status = "finished";
  while (sys().time() < t_end - 0.5 * dt && sys().steps() - step_start < options.max_steps) {
    if (stop()) {
      status = "interrupted";
      break;
    }
    const std::uint64_t quiet =
        control ? 1
                : quiet_advances(sys().time(), dt, next_snapshot, t_end,
                                 (options.max_steps - (sys().steps() - step_start)) / sim.steps_per_advance());
    if (quiet > 1) {  // several at once: equal particles fuse the half kicks of consecutive steps
      sim.advance_many(quiet);
      progress.update(sys().time(), t_end, n * static_cast<double>(sys().steps() - step_start));
      continue;
    }
    const bool snapshot = sys().time() + dt >= next_snapshot - 0.5 * dt;
    const bool measure = control && control->due(sys().steps() + 1);  // a sheared scene: one DEM step per advance
    if (snapshot || measure) sim.advance(&pairs);
    else sim.advance();
    if (measure) steer(*control, scene, sim.dem(), meter.shear_stress(pairs));
    if (snapshot) {
      rec.snapshot(pairs, summary);
      next_snapshot += interval;
    }
    progress.update(sys().time(), t_end, n * static_cast<double>(sys().steps() - step_start));
  }
  progress.finish();
  if (status == "finished" && sys().time() < t_end - 0.5 * dt) status = "stopped";
  return status;
}

}  // namespace cgcm::app
