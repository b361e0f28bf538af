#include "solver/simulation/run_start.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "solver/dem/shear.hpp"
#include "solver/io/checkpoint.hpp"
#include "solver/io/hdf5_identity.hpp"
#include "solver/io/run_files.hpp"
#include "solver/io/snapshot.hpp"
#include "solver/scene/scene_reader.hpp"
#include "solver/scene/scene_writer.hpp"
#include "solver/simulation/gas_checkpoint.hpp"
#include "solver/simulation/system_builder.hpp"

namespace cgcm::simulation {

namespace {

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

// The file a --start-from names: RUN_DIR means its checkpoint.
std::filesystem::path start_file(const std::filesystem::path& from) {
  const std::filesystem::path file =
      std::filesystem::is_directory(from) ? io::checkpoint_path(from) : std::filesystem::path(from);
  if (!std::filesystem::exists(file)) throw std::runtime_error("--start-from: no checkpoint " + file.string());
  return file;
}

// --start-from a snapshot (RUN/hdf5/snapshot_*.h5): the particles (positions, velocities,
// spins) at that time, e.g. inside a fluidized window of a run that later slugs. A snapshot
// holds no tangential springs and no restartable gas state: the springs start from zero and
// the gas from this scene's initial state; the record says so.
Start start_from_snapshot(const scene::Scene& scene, const StartFrom& from, std::string hash) {
  const io::Snapshot snap = io::read_snapshot(from.file);
  dem::Particles p = snapshot_particles(snap, scene);
  adopt_particles(p, scene, from);
  dem::System sys(make_system_config(scene), std::move(p));
  auto sim = std::make_unique<Simulation>(scene, std::move(sys), std::nullopt);
  return {std::move(sim), {io::make_run_id(), scene.text, std::move(hash), from.record}};
}

// --start-from a checkpoint: the particles (positions, velocities, spins), their tangential
// histories and, when both runs couple the same gas grid, the gas state of another run,
// stepped on with this scene's physics from t = 0; every other difference is recorded.
Start start_from_checkpoint(const scene::Scene& scene, const StartFrom& from, std::string hash) {
  const io::Checkpoint ck = io::read_checkpoint(from.file);
  // the owned particles (a decomposed run's checkpoint holds no neighbour list or ghosts, so
  // not system_state, which needs them)
  dem::Particles p = ck.particles;
  adopt_particles(p, scene, from);
  dem::System sys(make_system_config(scene), std::move(p));
  sys.seed_history(ck.history_id_a, ck.history_id_b, ck.history_displacement);
  std::optional<gas::GasState> gas;
  if (from.carry_gas) gas = started_gas(ck);
  auto sim = std::make_unique<Simulation>(scene, std::move(sys), std::move(gas));
  return {std::move(sim), {io::make_run_id(), scene.text, std::move(hash), from.record}};
}

}  // namespace

StartFrom resolve_start_from(const scene::Scene& scene, const std::filesystem::path& from) {
  StartFrom r;
  r.file = start_file(from);
  r.snapshot = r.file.filename().string().starts_with("snapshot_");
  const io::FileHeader h =
      r.snapshot ? io::read_file_header(r.file, io::snapshot_format, io::snapshot_format_version)
                 : io::read_file_header(r.file, io::checkpoint_format, io::checkpoint_format_version);
  const io::RunInfo& run = h.identity.run;
  const scene::Scene other = run_started_from(scene, run.scene_text, r.file);
  if (!other.shear.controlled()) r.other_rate = other.shear.rate;
  nlohmann::json record = {{r.snapshot ? "snapshot" : "checkpoint", r.file.string()},
                           {"run_id", run.run_id},
                           {"scene_hash", run.scene_hash},
                           {"time_s", h.time},
                           {"step", h.step},
                           {"changes", scene::scene_differences(run.scene_text, scene.text, {"name", "run."})}};
  if (r.snapshot) {
    if (other.shear.rate != 0.0 || scene.shear.rate != 0.0)
      throw std::runtime_error("--start-from " + r.file.string() +
                               ": a snapshot start is for unsheared runs (a sheared start needs the image offset and "
                               "springs of a checkpoint: give RUN_DIR or its checkpoint.h5); nothing was written");
    record["contact_history"] = "reset";
  } else {
    r.carry_gas = scene.effects.gas && other.effects.gas && other.gas.cell_size == scene.gas.cell_size;
  }
  record["gas_state"] = r.carry_gas ? "carried" : (scene.effects.gas ? "fresh" : "none");
  r.record = record.dump();
  return r;
}

dem::Particles snapshot_particles(const io::Snapshot& snap, const scene::Scene& scene) {
  dem::Particles p;
  for (std::size_t i = 0; i < snap.n_particles(); ++i)
    p.add(snap.position[i], snap.velocity[i], snap.radius[i], scene.material.rho_p, snap.material[i], snap.id[i],
          snap.angular_velocity[i]);
  return p;
}

void adopt_particles(dem::Particles& p, const scene::Scene& scene, const StartFrom& from) {
  p.clear_ghosts();
  for (std::size_t i = 0; i < p.n_owned; ++i) p.external_force[i] = {};
  dem::PeriodicBox change = make_system_config(scene).box;
  change.shear_rate = scene.shear.rate - from.other_rate.value_or(change.rate_of_image_speed(p.shear.velocity));
  if (change.shear_rate != 0.0)  // keep the peculiar velocities, change the streaming profile
    dem::add_streaming_profile(p, change, scene.effects.rotation);
  if (scene.shear.controlled()) p.shear.velocity = 0.0;  // start at the scene's rate, not the other run's image speed
}

std::optional<gas::GasState> started_gas(const io::Checkpoint& ck) {
  std::optional<gas::GasState> gas = gas_state(ck);
  if (gas) {
    gas->time = 0.0;  // the new run's clock starts at 0 (the System's too)
    gas->steps = 0;
  }
  return gas;
}

namespace {
// A new run may go into dir: it holds no run, or force.
void check_new(const std::filesystem::path& dir, bool force) {
  if (io::holds_a_run(dir) && !force)
    throw std::runtime_error(
        fmt::format("{} already holds a run (summary.json, snapshots or a checkpoint); pass "
                    "--resume to continue it, --force to replace it or --out another "
                    "directory: nothing was written",
                    dir.string()));
}

// The checkpoint a --resume continues, checked against the scene.
io::Checkpoint resume_point(const scene::Scene& scene, const StartRequest& options) {
  const std::filesystem::path& dir = options.dir;
  if (!options.start_from.empty())
    throw std::runtime_error("--resume continues the run in --out; --start-from begins a new one: give one of them");
  if (!std::filesystem::exists(io::checkpoint_path(dir)))
    throw std::runtime_error(fmt::format("--resume: {} holds no checkpoint.h5 to resume from", dir.string()));
  io::Checkpoint ck = io::read_checkpoint(io::checkpoint_path(dir));
  const scene::Scene recorded = scene::parse_recorded_scene(ck.run.scene_text, (dir / "scene.toml").string());
  if (!scene::same_physics(recorded, scene))
    throw std::runtime_error(
        fmt::format("--resume: {} does not simulate the same physics as the run in {} (only the name, [run] duration, "
                    "snapshot_interval and outputs may change); start a new run with --out",
                    scene.file.string(), dir.string()));
  if (scene.effects.gas && !ck.gas)
    throw std::runtime_error("--resume: " + io::checkpoint_path(dir).string() +
                             " holds no gas state for this gas-coupled scene");
  return ck;
}
}  // namespace

Start open_run(const scene::Scene& scene, const StartRequest& options) {
  const std::string hash = fmt::format("{:016x}", scene.hash);
  if (!options.resume) {
    check_new(options.dir, options.force);
    if (!options.start_from.empty()) {
      const StartFrom from = resolve_start_from(scene, options.start_from);
      return from.snapshot ? start_from_snapshot(scene, from, hash) : start_from_checkpoint(scene, from, hash);
    }
    return {std::make_unique<Simulation>(scene), {io::make_run_id(), scene.text, hash}};
  }
  const io::Checkpoint ck = resume_point(scene, options);
  auto sim = std::make_unique<Simulation>(
      scene, dem::System::restore(make_system_config(scene), io::system_state(ck)), gas_state(ck));
  return {std::move(sim), {ck.run.run_id, scene.text, hash, ck.run.started_from}};
}

io::RunInfo run_identity(const scene::Scene& scene, const StartRequest& options) {
  const std::string hash = fmt::format("{:016x}", scene.hash);
  if (!options.resume) {
    check_new(options.dir, options.force);
    if (!options.start_from.empty())
      return {io::make_run_id(), scene.text, hash, resolve_start_from(scene, options.start_from).record};
    return {io::make_run_id(), scene.text, hash};
  }
  const io::Checkpoint ck = resume_point(scene, options);
  return {ck.run.run_id, scene.text, hash, ck.run.started_from};
}

}  // namespace cgcm::simulation
