#include "solver/app/run_summary.hpp"

#include "solver/dem/observables.hpp"
#include "solver/io/checkpoint.hpp"

namespace cgcm::app {

namespace {

// A sum over the processes of a decomposed run (the System's halo), the value itself serially.
double total(const dem::System& sys, double local) { return sys.halo() ? sys.halo()->sum_over_ranks(local) : local; }

// Kinetic energy (translational, rotational) and momentum of the particles (all processes).
nlohmann::json budget(const dem::System& sys) {
  const dem::Particles& p = sys.particles();
  const double kt = total(sys, dem::kinetic_energy(p, false));
  const double k_all = total(sys, dem::kinetic_energy(p, true));
  const cgcm::Vec3 m = dem::momentum(p);
  const cgcm::Vec3 mom{total(sys, m.x), total(sys, m.y), total(sys, m.z)};
  return {{"kinetic_translational_J", kt},
          {"kinetic_rotational_J", k_all - kt},
          {"momentum_kg_m_s", {mom.x, mom.y, mom.z}},
          {"mass_kg", total(sys, dem::total_mass(p))}};
}

// Largest over the mean of a per-process value (1 serially), and the largest.
nlohmann::json spread(const dem::System& sys, double local) {
  if (!sys.halo()) return {{"max", local}, {"max_over_mean", 1.0}};
  const double mx = sys.halo()->max_over_ranks(local), sum = sys.halo()->sum_over_ranks(local);
  const double ranks = sys.halo()->sum_over_ranks(1.0);
  return {{"max", mx}, {"max_over_mean", sum > 0.0 ? mx * ranks / sum : 1.0}};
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
  summary["particles"] = static_cast<std::uint64_t>(total(sys, static_cast<double>(sys.particles().n_owned)));
  summary["dt"] = sys.dt();
  summary["skin_m"] = sys.skin();  // the Verlet skin ([neighbour] skin x the largest diameter)
  if (sim.has_gas())
    summary["gas"] = {{"cells", sim.gas()->grid().dims()}, {"dem_steps_per_gas_step", scene.gas.dem_steps_per_gas_step}};
  summary["budget_initial"] = budget(sys);
  if (scene.shear.rate != 0.0)
    summary["shear"] = {{"rate_1_s", scene.shear.rate}, {"gradient", "z"}, {"flow", "x"},
                        {"offset_initial_m", sys.particles().shear.offset}, {"series", nlohmann::json::array()}};
  if (scene.shear.controlled()) {  // rate_1_s is then the start's; each entry's rate_1_s is the rate at that step
    summary["shear"]["stress_applied_Pa"] = *scene.shear.stress;
    summary["shear"]["plate_mass"] = scene.shear.plate_mass;
    summary["shear"]["control_interval"] = scene.shear.control_interval;
  }
  if (resumed) summary["resumed_at"] = {{"time_s", sys.time()}, {"step", sys.steps()}};
  return summary;
}

nlohmann::json shear_entry(const io::ShearRecord& r, double time, std::uint64_t step) {
  return {{"time_s", time},
          {"step", step},
          {"rate_1_s", r.rate},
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
  const double n = total(sys, static_cast<double>(sys.particles().n_owned));
  summary["time_s"] = sys.time();
  summary["steps"] = sys.steps();
  summary["neighbour_rebuilds"] = sys.rebuilds();
  summary["wall_s"] = wall;
  summary["particle_steps_per_s"] = wall > 0.0 ? n * static_cast<double>(steps_run) / wall : 0.0;
  summary["budget_final"] = budget(sys);
  if (sys.halo()) {  // the load of a decomposed run: per-process particles and wall time of each part
    summary["processes"] = static_cast<int>(sys.halo()->sum_over_ranks(1.0));
    summary["load"]["particles"] = spread(sys, static_cast<double>(sys.particles().n_owned));
    if (const auto* drv = sim.gas_driver())
      for (const auto& [part, s] : {std::pair{"dem", drv->cost().dem}, {"mapping", drv->cost().mapping},
                                    {"gas", drv->cost().gas}, {"interpolation", drv->cost().interpolation}})
        summary["load"]["cost_s"][part] = spread(sys, s);
  }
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
