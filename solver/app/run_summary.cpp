#include "solver/app/run_summary.hpp"

#include "solver/dem/observables.hpp"
#include "solver/io/checkpoint.hpp"

namespace cgcm::app {

namespace {

// Kinetic energy (translational, rotational) and momentum of the owned particles.
nlohmann::json budget(const dem::Particles& p) {
  const double kt = dem::kinetic_energy(p, false);
  const cgcm::Vec3 mom = dem::momentum(p);
  return {{"kinetic_translational_J", kt},
          {"kinetic_rotational_J", dem::kinetic_energy(p, true) - kt},
          {"momentum_kg_m_s", {mom.x, mom.y, mom.z}},
          {"mass_kg", dem::total_mass(p)}};
}

}  // namespace

nlohmann::json summary_start(const scene::Scene& scene, const simulation::Simulation& sim, const io::RunInfo& info,
                             bool resumed) {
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
    summary["gas"] = {{"cells", sim.gas_output().n}, {"dem_steps_per_gas_step", scene.gas.dem_steps_per_gas_step}};
  summary["budget_initial"] = budget(sys.particles());
  if (scene.shear.rate != 0.0)
    summary["shear"] = {{"rate_1_s", scene.shear.rate}, {"gradient", "z"}, {"flow", "x"},
                        {"offset_initial_m", sys.particles().shear.offset}, {"series", nlohmann::json::array()}};
  if (resumed) summary["resumed_at"] = {{"time_s", sys.time()}, {"step", sys.steps()}};
  return summary;
}

nlohmann::json shear_entry(const io::ShearRecord& r, double time, std::uint64_t step) {
  return {{"time_s", time},
          {"step", step},
          {"offset_m", r.offset},
          {"temperature", r.temperature},
          {"pressure_Pa", r.pressure},
          {"shear_stress_Pa", r.shear_stress},
          {"stress_contact_Pa", r.stress_contact},
          {"stress_kinetic_Pa", r.stress_kinetic},
          {"layer_mean_cx_m_s", r.layer_mean_cx},
          {"temperature_local", r.temperature_local}};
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

}  // namespace cgcm::app
