#include "solver/app/run_driver.hpp"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <iostream>
#include <initializer_list>
#include <memory>
#include <optional>
#include <stdexcept>

#include "solver/app/progress_line.hpp"
#include "solver/dem/diverged.hpp"
#include "solver/dem/observables.hpp"
#include "solver/dem/shear.hpp"
#include "solver/io/atomic_file.hpp"
#include "solver/io/checkpoint.hpp"
#include "solver/io/coordination.hpp"
#include "solver/io/run_info.hpp"
#include "solver/io/snapshot.hpp"
#include "solver/io/vtk_series.hpp"
#include "solver/scene/scene_reader.hpp"
#include "solver/simulation/system_builder.hpp"
#include "solver/scene/scene_writer.hpp"
#include "solver/simulation/simulation.hpp"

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

// Kinetic energy (translational, rotational) and momentum of the owned particles.
nlohmann::json budget(const dem::Particles& p) {
  const double kt = dem::kinetic_energy(p, false);
  const cgcm::Vec3 mom = dem::momentum(p);
  return {{"kinetic_translational_J", kt},
          {"kinetic_rotational_J", dem::kinetic_energy(p, true) - kt},
          {"momentum_kg_m_s", {mom.x, mom.y, mom.z}},
          {"mass_kg", dem::total_mass(p)}};
}

// gas::GasState <-> the flat arrays of io::Checkpoint::Gas (face component d at d n + c).
io::Checkpoint::Gas gas_checkpoint(const gas::GasState& st) {
  io::Checkpoint::Gas g;
  g.n_cells = st.p.size();
  for (int d = 0; d < 3; ++d) {
    const auto k = static_cast<std::size_t>(d);
    g.u.insert(g.u.end(), st.u[k].begin(), st.u[k].end());
    g.eps_face.insert(g.eps_face.end(), st.eps_f[k].begin(), st.eps_f[k].end());
    g.h_prev.insert(g.h_prev.end(), st.h_prev[k].begin(), st.h_prev[k].end());
  }
  g.p = st.p;
  g.eps_cell = st.eps_c;
  g.rho_bar = st.rho_bar;
  g.dt_prev = st.dt_prev;
  g.time = st.time;
  g.steps = st.steps;
  return g;
}

std::optional<gas::GasState> gas_state(const io::Checkpoint& ck) {
  if (!ck.gas) return std::nullopt;
  const io::Checkpoint::Gas& g = *ck.gas;
  const auto n = static_cast<std::ptrdiff_t>(g.n_cells);
  gas::GasState st;
  for (int d = 0; d < 3; ++d) {
    const auto k = static_cast<std::size_t>(d);
    st.u[k].assign(g.u.begin() + d * n, g.u.begin() + (d + 1) * n);
    st.eps_f[k].assign(g.eps_face.begin() + d * n, g.eps_face.begin() + (d + 1) * n);
    st.h_prev[k].assign(g.h_prev.begin() + d * n, g.h_prev.begin() + (d + 1) * n);
  }
  st.p = g.p;
  st.eps_c = g.eps_cell;
  st.rho_bar = g.rho_bar;
  st.dt_prev = g.dt_prev;
  st.time = g.time;
  st.steps = static_cast<std::size_t>(g.steps);
  return st;
}

bool holds_a_run(const std::filesystem::path& dir) {
  for (const char* f : {"summary.json", "particles.pvd", "checkpoint.h5", "hdf5", "vtk", "scene.toml"})
    if (std::filesystem::exists(dir / f)) return true;
  return false;
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  io::write_atomically(file, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  });
}

// --force: the files an earlier run left in `dir` (only the names cgcm writes), so that no
// snapshot of the old run survives among the new ones (an analysis pools every
// hdf5/snapshot_*.h5 it finds). Called once the new run has been set up without error.
void remove_previous_run(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  const auto remove_matching = [](const fs::path& d, const std::string& prefix, std::initializer_list<const char*> exts) {
    if (!fs::is_directory(d)) return;
    std::vector<fs::path> doomed;
    for (const auto& e : fs::directory_iterator(d)) {
      const std::string name = e.path().filename().string();
      if (!e.is_regular_file() || !name.starts_with(prefix)) continue;
      for (const char* x : exts)
        if (name.ends_with(x)) doomed.push_back(e.path());
    }
    for (const auto& f : doomed) fs::remove(f);
  };
  remove_matching(dir / "hdf5", "snapshot_", {".h5", ".h5.tmp"});
  remove_matching(dir / "vtk", "", {".vtp", ".vti", ".tmp"});
  for (const char* f : {"particles.pvd", "fields.pvd", "checkpoint.h5", "summary.json"}) fs::remove(dir / f);
}

// The simulation to step and the identity its files carry: a new run, or the run in `dir`
// continued from its checkpoint. Everything is checked here, before a file is touched.
struct Start {
  std::unique_ptr<simulation::Simulation> simulation;
  io::RunInfo info;
};

// --start-from: the particles (positions, velocities, spins), their tangential histories
// and, when both runs couple the same gas grid, the gas state of another run's checkpoint,
// stepped on with this scene's physics from t = 0. The particles themselves (box, sizes,
// density) must be the same; every other difference is listed in the summary.
// The scene of the run started from, whose particles (box, sizes, density) must be this scene's.
scene::Scene run_started_from(const scene::Scene& scene, const std::string& recorded_text,
                              const std::filesystem::path& file) {
  const scene::Scene other = scene::parse_recorded_scene(recorded_text, file.string());
  const auto& a = other.material;
  const auto& b = scene.material;
  if (other.domain.size != scene.domain.size || a.d != b.d || a.d_min != b.d_min || a.d_max != b.d_max ||
      a.rho_p != b.rho_p)
    throw std::runtime_error(fmt::format(
        "--start-from {}: {} has other particles or another box ([domain] size, [material] d, d_min, d_max and "
        "rho_p must be those of the run started from); nothing was written",
        file.string(), scene.file.string()));
  return other;
}

// --start-from a snapshot (RUN/hdf5/snapshot_*.h5): the particles (positions, velocities,
// spins) at that time, e.g. inside a fluidized window of a run that later slugs. A snapshot
// holds no tangential springs and no restartable gas state: the springs start from zero and
// the gas from this scene's initial state; the record says so.
Start start_from_snapshot(const scene::Scene& scene, const std::filesystem::path& file, std::string hash) {
  const io::Snapshot snap = io::read_snapshot(file);
  const scene::Scene other = run_started_from(scene, snap.run.scene_text, file);
  if (other.shear.rate != 0.0 || scene.shear.rate != 0.0)
    throw std::runtime_error("--start-from " + file.string() +
                             ": a snapshot start is for unsheared runs (a sheared start needs the image offset and "
                             "springs of a checkpoint: give RUN_DIR or its checkpoint.h5); nothing was written");
  dem::Particles p;
  for (std::size_t i = 0; i < snap.n_particles(); ++i)
    p.add(snap.position[i], snap.velocity[i], snap.radius[i], scene.material.rho_p, snap.material[i], snap.id[i],
          snap.angular_velocity[i]);
  dem::System sys(simulation::make_system_config(scene), std::move(p));
  const nlohmann::json record = {{"snapshot", file.string()},
                                 {"run_id", snap.run.run_id},
                                 {"scene_hash", snap.run.scene_hash},
                                 {"time_s", snap.time},
                                 {"step", snap.step},
                                 {"gas_state", scene.effects.gas ? "fresh" : "none"},
                                 {"contact_history", "reset"},
                                 {"changes", scene::scene_differences(snap.run.scene_text, scene.text, {"name", "run."})}};
  auto sim = std::make_unique<simulation::Simulation>(scene, std::move(sys), std::nullopt);
  return {std::move(sim), {io::make_run_id(), scene.text, std::move(hash), record.dump()}};
}

Start start_from(const scene::Scene& scene, const std::filesystem::path& from, std::string hash) {
  const std::filesystem::path file =
      std::filesystem::is_directory(from) ? io::checkpoint_path(from) : std::filesystem::path(from);
  if (!std::filesystem::exists(file)) throw std::runtime_error("--start-from: no checkpoint " + file.string());
  if (file.filename().string().starts_with("snapshot_")) return start_from_snapshot(scene, file, std::move(hash));
  const io::Checkpoint ck = io::read_checkpoint(file);
  const scene::Scene other = run_started_from(scene, ck.run.scene_text, file);
  dem::Particles p = io::system_state(ck).particles;  // with the other run's image offset
  p.clear_ghosts();
  for (std::size_t i = 0; i < p.n_owned; ++i) p.external_force[i] = {};
  dem::SystemConfig config = simulation::make_system_config(scene);
  if (other.shear.rate != scene.shear.rate) {  // keep the peculiar velocities, change the streaming profile
    dem::PeriodicBox change = config.box;
    change.shear_rate = scene.shear.rate - other.shear.rate;
    dem::add_streaming_profile(p, change, scene.effects.rotation);
  }
  dem::System sys(std::move(config), std::move(p));
  sys.seed_history(ck.history_id_a, ck.history_id_b, ck.history_displacement);
  std::optional<gas::GasState> gas;
  if (scene.effects.gas && other.effects.gas && other.gas.cell_size == scene.gas.cell_size) {
    gas = gas_state(ck);
    gas->time = 0.0;  // the new run's clock starts at 0 (sys.time() too)
    gas->steps = 0;
  }
  const nlohmann::json record = {{"checkpoint", file.string()},
                           {"run_id", ck.run.run_id},
                           {"scene_hash", ck.run.scene_hash},
                           {"time_s", ck.time},
                           {"step", ck.step},
                           {"gas_state", gas.has_value() ? "carried" : (scene.effects.gas ? "fresh" : "none")},
                           {"changes", scene::scene_differences(ck.run.scene_text, scene.text, {"name", "run."})}};
  auto sim = std::make_unique<simulation::Simulation>(scene, std::move(sys), std::move(gas));
  return {std::move(sim), {io::make_run_id(), scene.text, std::move(hash), record.dump()}};
}

Start open_run(const scene::Scene& scene, const RunOptions& options, const std::filesystem::path& dir) {
  const std::string hash = fmt::format("{:016x}", scene.hash);
  if (!options.resume) {
    if (holds_a_run(dir) && !options.force)
      throw std::runtime_error(
          fmt::format("{} already holds a run (summary.json, snapshots or a checkpoint); pass "
                      "--resume to continue it, --force to replace it or --out another "
                      "directory: nothing was written",
                      dir.string()));
    if (!options.start_from.empty()) return start_from(scene, options.start_from, hash);
    return {std::make_unique<simulation::Simulation>(scene), {io::make_run_id(), scene.text, hash}};
  }
  if (!options.start_from.empty())
    throw std::runtime_error("--resume continues the run in --out; --start-from begins a new one: give one of them");
  if (!std::filesystem::exists(io::checkpoint_path(dir)))
    throw std::runtime_error(fmt::format("--resume: {} holds no checkpoint.h5 to resume from", dir.string()));
  const io::Checkpoint ck = io::read_checkpoint(io::checkpoint_path(dir));
  const scene::Scene recorded = scene::parse_recorded_scene(ck.run.scene_text, (dir / "scene.toml").string());
  if (!scene::same_physics(recorded, scene))
    throw std::runtime_error(
        fmt::format("--resume: {} does not simulate the same physics as the run in {} (only the name, [run] duration, "
                    "snapshot_interval and outputs may change); start a new run with --out",
                    scene.file.string(), dir.string()));
  if (scene.effects.gas && !ck.gas)
    throw std::runtime_error("--resume: " + io::checkpoint_path(dir).string() +
                             " holds no gas state for this gas-coupled scene");
  auto sim = std::make_unique<simulation::Simulation>(
      scene, dem::System::restore(simulation::make_system_config(scene), io::system_state(ck)), gas_state(ck));
  return {std::move(sim), {ck.run.run_id, scene.text, hash, ck.run.started_from}};
}

// DIR/scene.toml: the effective scene (runs the same simulation with `cgcm run`), with a
// header saying where it came from; DIR/scene.original.toml: the file as given.
void write_scene_files(const std::filesystem::path& dir, const scene::Scene& scene) {
  std::string header = "# The scene of this run as it ran: " + scene.file.string();
  if (!scene.overrides.empty()) {
    header += " with";
    for (const auto& o : scene.overrides) header += " --set " + o;
  }
  header += "\n# (that file as given: scene.original.toml). `cgcm run` on this file runs the same simulation.\n";
  write_text(dir / "scene.toml", header + scene.text);
  write_text(dir / "scene.original.toml", scene.original_text);
}

// The last checkpoint known to be complete on disk (a --resume point).
struct LastCheckpoint {
  bool exists = false;
  double time = 0.0;
  std::uint64_t step = 0;
};

nlohmann::json summary_start(const scene::Scene& scene, const simulation::Simulation& sim, const io::RunInfo& info,
                             const RunOptions& options) {
  const dem::System& sys = sim.dem();
  nlohmann::json summary;
  summary["scene"] = {{"name", scene.name},
                      {"file", scene.file.string()},
                      {"hash", info.scene_hash},
                      {"overrides", scene.overrides},
                      {"effective", "scene.toml"},
                      {"original", "scene.original.toml"}};
  summary["cgcm_version"] = io::cgcm_version();
  summary["run_id"] = info.run_id;
  summary["particles"] = sys.particles().n_owned;
  summary["dt"] = sys.dt();
  if (sim.has_gas())
    summary["gas"] = {{"cells", sim.gas_output().n}, {"dem_steps_per_gas_step", scene.gas.coupling_interval}};
  summary["budget_initial"] = budget(sys.particles());
  if (scene.shear.rate != 0.0)
    summary["shear"] = {{"rate_1_s", scene.shear.rate}, {"gradient", "z"}, {"flow", "x"},
                        {"offset_initial_m", sys.particles().shear.offset}, {"series", nlohmann::json::array()}};
  if (options.resume) summary["resumed_at"] = {{"time_s", sys.time()}, {"step", sys.steps()}};
  return summary;
}

void summary_finish(nlohmann::json& summary, const simulation::Simulation& sim, const std::filesystem::path& dir,
                    const LastCheckpoint& ck, double wall, std::uint64_t steps_run) {
  const dem::System& sys = sim.dem();
  const double n = static_cast<double>(sys.particles().n_owned);
  summary["time_s"] = sys.time();
  summary["steps"] = sys.steps();
  summary["neighbour_rebuilds"] = sys.rebuilds();
  summary["wall_s"] = wall;
  summary["particle_steps_per_s"] = wall > 0.0 ? n * static_cast<double>(steps_run) / wall : 0.0;
  summary["budget_final"] = budget(sys.particles());
  if (summary.contains("shear")) summary["shear"]["offset_final_m"] = sys.particles().shear.offset;
  if (const auto* drv = sim.gas_driver()) {
    const auto& c = drv->cost();
    const auto m = drv->total_momentum();
    summary["gas"]["cost_s"] = {
        {"dem", c.dem}, {"mapping", c.mapping}, {"gas", c.gas}, {"interpolation", c.interpolation}};
    summary["gas"]["pressure_iterations_per_step"] =
        c.gas_steps > 0 ? static_cast<double>(c.pressure_iterations) / static_cast<double>(c.gas_steps) : 0.0;
    summary["gas"]["mixture_momentum_final_kg_m_s"] = {m[0], m[1], m[2]};
  }
  // The checkpoint to --resume from: the end state, or (diverged, failed) the last one written.
  summary["outputs"] = {{"paraview", (dir / "particles.pvd").string()},
                        {"hdf5", (dir / "hdf5").string()},
                        {"checkpoint", ck.exists ? io::checkpoint_path(dir).string() : ""}};
  if (ck.exists) summary["checkpoint"] = {{"time_s", ck.time}, {"step", ck.step}};
}

}  // namespace

nlohmann::json run_scene(const scene::Scene& scene, const RunOptions& options) {
  const std::filesystem::path dir =
      options.out_dir.empty() ? std::filesystem::path("runs") / scene.name : options.out_dir;
  Start start = open_run(scene, options, dir);  // throws before anything is written
  simulation::Simulation& sim = *start.simulation;
  const io::RunInfo& info = start.info;
  dem::System& sys = sim.dem();
  nlohmann::json summary = summary_start(scene, sim, info, options);
  // a particle file taken as given may hold overlaps whose stored energy launches particles
  // faster than the time step resolves: say so before running
  if (const std::string w = options.resume ? "" : simulation::overlap_warning(scene, sim.dem()); !w.empty()) {
    std::cerr << "cgcm: warning: " << w << "\n";
    summary["warnings"].push_back(w);
  }
  for (const std::string& d : scene.deprecations) {
    std::cerr << "cgcm: note: " << d << "\n";
    summary["warnings"].push_back(d);
  }
  if (!info.started_from.empty()) summary["started_from"] = nlohmann::json::parse(info.started_from);
  LastCheckpoint last;
  if (options.resume) last = {true, sys.time(), sys.steps()};

  // Snapshots are written atomically (tmp + rename) but not fsync'ed (that costs ~0.5 s
  // each here); the checkpoint and the summary are also flushed to disk. A resumed run
  // keeps its run id, so it may replace its own files.
  const bool may_replace = options.force || options.resume;
  const io::WriteOptions snapshot_options{may_replace, false};
  const io::WriteOptions checkpoint_options{may_replace, true};
  std::optional<io::VtkSeries> vtk;

  // DEM state, contact history and (with gas) the gas state, for a bit-exact --resume
  const auto checkpoint = [&](const io::WriteOptions& how) {
    io::Checkpoint ck = io::make_checkpoint(sys, info);
    if (const auto* g = sim.gas()) ck.gas = gas_checkpoint(g->save_state());
    io::write_checkpoint(io::checkpoint_path(dir), ck, how);
    last = {true, sys.time(), sys.steps()};
  };
  std::vector<dem::PairForce> pairs;
  std::size_t snapshots = 0;
  const auto snapshot = [&] {
    const auto& p = sys.particles();
    std::optional<io::GasFields> gas;
    if (sim.has_gas()) {
      const auto g = sim.gas_output();
      io::GasFields f;
      f.grid = {g.n, {0.0, 0.0, 0.0}, {g.h, g.h, g.h}};
      f.fields = {{"phi", "1", 1, g.phi}, {"u_g", "m/s", 3, g.u_g}, {"p_g", "Pa", 1, g.p_g}};
      gas = std::move(f);
    }
    if (scene.shear.rate != 0.0) {  // the whole-box T and stress of eqs. (2.15)-(2.16) at every snapshot
      const io::ShearRecord r = io::make_shear_record(sys, pairs);
      summary["shear"]["series"].push_back({{"time_s", sys.time()},
                                            {"step", sys.steps()},
                                            {"offset_m", r.offset},
                                            {"temperature", r.temperature},
                                            {"pressure_Pa", r.pressure},
                                            {"shear_stress_Pa", r.shear_stress},
                                            {"stress_contact_Pa", r.stress_contact},
                                            {"stress_kinetic_Pa", r.stress_kinetic},
                                            {"layer_mean_cx_m_s", r.layer_mean_cx},
                                            {"temperature_local", r.temperature_local}});
    }
    if (scene.run.hdf5) {
      io::Snapshot snap = io::make_snapshot(sys, pairs, info);
      snap.gas = gas;
      io::write_snapshot(io::snapshot_path(dir / "hdf5", sys.steps()), snap, snapshot_options);
    }
    if (scene.run.vtk) {
      vtk->write_particles(p, io::coordination_numbers(pairs, p.n_owned), sys.time(), sys.steps());
      if (gas) {
        std::vector<io::FieldView> views;
        for (const auto& f : gas->fields) views.push_back(f.view());
        vtk->write_fields(gas->grid, views, sys.time(), sys.steps());
      }
    }
    ++snapshots;
    // A checkpoint with every snapshot (atomic, not fsync'ed): a run killed outright (no
    // Ctrl-C, e.g. a cluster's wall-time limit) resumes from its last snapshot with --resume.
    checkpoint(snapshot_options);
  };

  InterruptGuard guard;
  ProgressLine progress(options.progress && ::isatty(STDERR_FILENO) != 0);
  const double dt = sim.advance_time();  // one DEM step, or one coupling interval with gas
  const double t_end = scene.run.duration;
  const double interval = scene.run.snapshot_interval > 0.0 ? scene.run.snapshot_interval : t_end;
  // the first snapshot time after the current time (a resumed run continues the cadence)
  double next_snapshot = interval * (std::floor(sys.time() / interval + 0.5 * dt / interval) + 1.0);
  std::string status = "finished", error;
  const auto wall_start = std::chrono::steady_clock::now();
  const std::uint64_t step_start = sys.steps();
  const double n = static_cast<double>(sys.particles().n_owned);
  // diverged: the physics (state non-finite or exploding); failed: anything else (a write
  // error, a bad path, no memory). Neither writes a checkpoint of a state that may be
  // half-updated: the last one written stays the resume point.
  try {
    if (options.force && !options.resume) remove_previous_run(dir);
    std::filesystem::create_directories(dir / "hdf5");
    write_scene_files(dir, scene);
    vtk.emplace(dir, info.run_id, options.force, /*durable=*/false);
    if (options.resume) vtk->drop_after(sys.time());
    while (sys.time() < t_end - 0.5 * dt && sys.steps() - step_start < options.max_steps) {
      if (g_interrupted.load()) {
        status = "interrupted";
        break;
      }
      if (sys.time() + dt >= next_snapshot - 0.5 * dt) {
        sim.advance(&pairs);
        snapshot();
        next_snapshot += interval;
      } else {
        sim.advance();
      }
      progress.update(sys.time(), t_end, n * static_cast<double>(sys.steps() - step_start));
    }
    if (status == "finished" && sys.time() < t_end - 0.5 * dt) status = "stopped";
    checkpoint(checkpoint_options);
  } catch (const dem::DivergedError& e) {
    status = "diverged";
    error = e.what();
  } catch (const std::exception& e) {
    status = "failed";
    error = e.what();
  }
  progress.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  summary["status"] = status;
  if (!error.empty()) summary["error"] = error;
  summary["snapshots"] = snapshots;
  summary_finish(summary, sim, dir, last, wall, sys.steps() - step_start);
  try {
    write_text(dir / "summary.json", summary.dump(2) + "\n");
  } catch (const std::exception& e) {
    summary["status"] = "failed";
    summary["error"] = (error.empty() ? "" : error + "; then ") + "summary.json not written: " + e.what();
  }
  return summary;
}

}  // namespace cgcm::app
