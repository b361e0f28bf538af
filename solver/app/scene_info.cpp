#include "solver/app/scene_info.hpp"

#include "solver/app/cost_model.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "closures/kinetic_theory.hpp"
#include "solver/dem/material.hpp"
#include "solver/dem/time_step.hpp"
#include "solver/physics/characteristic_scales.hpp"
#include "solver/physics/modified_cohesion.hpp"
#include "solver/coupling/defaults.hpp"
#include "solver/simulation/initial_particles.hpp"
#include "solver/scene/scene_reader.hpp"
#include "solver/simulation/system_builder.hpp"

namespace cgcm::app {

namespace {

const char* name_of(scene::Cohesion c) {
  return c == scene::Cohesion::none ? "off" : c == scene::Cohesion::plain ? "plain (eq. 2.8)" : "modified (eq. 2.10)";
}

// A sheared scene: the rate in the scales of the scene, and at the initial agitation
// (T0 = speed_rms^2 / 3) the dimensionless shear rate gamma_dot d / sqrt(T0) and the
// inertial number I = gamma_dot d / sqrt(p / rho_s) with p = rho_s H(phi) T0 of eq. (3.5).
// The sheared steady state sets its own T; these say where the start lies.
nlohmann::json shear_info(const scene::Scene& s, double phi, double g) {
  const double rate = s.shear.rate, d = s.material.d;
  nlohmann::json j = {{"rate_1_s", rate},
                      {"rate_tau_st", rate * scene::stokes_time(s)},
                      {"rate_sqrt_d_over_g", rate * std::sqrt(d / g)},
                      {"neighbour_speed_m_s", std::abs(rate) * d},
                      {"face_speed_m_s", 0.5 * std::abs(rate) * s.domain.size[2]},
                      {"strain", std::abs(rate) * s.run.duration}};
  if (s.shear.controlled()) {  // the rate is the start's; the plate in the particles' mass per area
    const double m_area = s.material.rho_p * phi * s.domain.size[2];
    j["stress_controlled"] = {{"stress_Pa", *s.shear.stress},
                              {"plate_mass_kg_m2", s.shear.plate_mass * m_area},
                              {"control_interval", s.shear.control_interval},
                              {"max_rate_1_s", scene::resolved_shear_rate(s)}};
  }
  const double t0 = s.initial.speed_rms * s.initial.speed_rms / 3.0;
  if (t0 > 0.0) {
    closures::Parameters cp;
    cp.d = d;
    cp.rho_s = s.material.rho_p;
    cp.e_p = s.material.e_p;
    cp.mu_p = s.material.mu_p;
    j["initial_T"] = t0;
    j["rate_d_over_sqrt_T0"] = std::abs(rate) * d / std::sqrt(t0);
    j["inertial_number_T0"] = std::abs(rate) * d / std::sqrt(closures::pressure_factor(phi, cp) * t0);
  }
  return j;
}

// The particles the run starts with: estimated from phi V / V_p, or read and validated from
// the file as `cgcm run` does (then also its largest overlap and the overlap warning).
struct ParticleCount {
  double n = 0.0;    // particles
  double phi = 0.0;  // their solid fraction
};

ParticleCount add_particles(nlohmann::json& j, const scene::Scene& s) {
  const double volume = s.domain.size[0] * s.domain.size[1] * s.domain.size[2];
  const double vp = std::numbers::pi * s.material.d * s.material.d * s.material.d / 6.0;
  ParticleCount pc{std::round(s.initial.phi * volume / vp), s.initial.phi};
  if (s.initial.kind == scene::InitialKind::file) {
    const dem::System sys(simulation::make_system_config(s), simulation::read_particle_file(s));
    const auto& p = sys.particles();
    pc.n = static_cast<double>(p.n_owned);
    double v = 0.0;
    for (std::size_t i = 0; i < p.n_owned; ++i) v += 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[i], 3);
    pc.phi = v / volume;
    const auto r = simulation::largest_overlap(sys);
    j["particles"]["file"] = s.initial.file.string();
    j["particles"]["largest_overlap"] = {{"fraction_of_contact_distance", r.fraction},
                                         {"launch_speed", r.launch_speed},
                                         {"heavy", r.heavy(s.time_step.max_impact_speed)},
                                         {"relaxed_before_run", s.initial.relax},
                                         {"ids", {r.id_i, r.id_j}}};
    if (const std::string w = simulation::overlap_warning(s, sys); !w.empty()) j["warnings"].push_back(w);
  }
  for (const std::string& w : s.deprecations) j["warnings"].push_back(w);
  j["particles"]["count"] = pc.n;
  j["particles"]["count_estimate"] = pc.n;  // the name before files were read; same value
  j["particles"]["count_source"] = s.initial.kind == scene::InitialKind::file ? "file" : "phi V / V_p";
  j["particles"]["phi"] = pc.phi;
  j["particles"]["d"] = s.material.d;
  j["particles"]["rho_p"] = s.material.rho_p;
  return pc;
}

// The gas grid (scene::gas_cells, as the run builds it) and the coupling.
nlohmann::json gas_info(const scene::Scene& s) {
  const auto n = scene::gas_cells(s);
  const std::array<long long, 3> cells{n[0], n[1], n[2]};
  return {{"cells", cells},
          {"cell_count", cells[0] * cells[1] * cells[2]},
          {"cell_size_d", s.gas.cell_size / s.material.d},
          {"drag", s.gas.drag == scene::DragLawName::wen_yu ? "wen_yu" : "beetstra"},
          {"coupling_interval", s.gas.dem_steps_per_gas_step}};
}

// Table 1 quantities for these particles in this gas at |g| (also when gravity is off: then
// at the standard g, for reference), and the modified-cohesion constants (eqs. 2.11-2.12).
// Returns the g used.
double add_characteristic(nlohmann::json& j, const scene::Scene& s) {
  const auto& m = s.material;
  const double g = std::sqrt(s.gravity[0] * s.gravity[0] + s.gravity[1] * s.gravity[1] + s.gravity[2] * s.gravity[2]);
  physics::ScaleInputs in;
  in.d = m.d;
  in.rho_p = m.rho_p;
  in.g = g > 0.0 ? g : scene::kStandardGravity;
  in.rho_g = s.gas.rho_g;
  in.mu_g = s.gas.mu_g;
  in.hamaker = m.A_real;
  in.s_min = m.s_min_real;
  in.drag.model = s.gas.drag == scene::DragLawName::wen_yu ? physics::DragModel::wen_yu : physics::DragModel::beetstra;
  const auto sc = physics::characteristic_scales(in);
  j["characteristic"] = {
      {"g_used", in.g},    {"tau_st", sc.tau_st},       {"v_t", sc.v_t}, {"Fr_p", sc.froude}, {"Re_p", sc.reynolds},
      {"St_p", sc.stokes}, {"F_coh_max", sc.f_coh_max}, {"Bo", sc.bond}};
  if (s.effects.cohesion == scene::Cohesion::modified) {
    const auto mc = physics::solve_modified_cohesion({m.Y_real, m.Y_soft, m.s_min_real, 0.5 * m.d, 0.5 * m.d});
    j["modified_cohesion"] = {{"theta", mc.theta}, {"s_min_S", mc.s_min_soft}, {"s_o", mc.s_o}};
  }
  return in.g;
}

// dt and the stability limits it comes from (t_c/10, 0.2 t_Rayleigh). Returns the steps of the run.
double add_time_step(nlohmann::json& j, const scene::Scene& s) {
  const auto& m = s.material;
  const dem::MaterialTable mats({dem::Material{m.Y_soft, m.nu, m.e_p, m.mu_p, m.rho_p}});
  const double r_min = 0.5 * (m.d_min > 0.0 ? m.d_min : m.d);
  const auto lim = dem::time_step_limit(mats, r_min, s.time_step.max_impact_speed, s.time_step.safety);
  const bool explicit_dt = s.time_step.rule == scene::TimeStepRule::explicit_dt;
  const double dt = explicit_dt ? s.time_step.dt : lim.recommended;
  j["time_step"] = {{"rule", explicit_dt ? "explicit" : "auto"},
                    {"dt", dt},
                    {"stability_limit", lim.limit},
                    {"hertz_contact_time", lim.hertz_time},
                    {"rayleigh_time", lim.rayleigh_time},
                    {"max_impact_speed", s.time_step.max_impact_speed}};
  return std::ceil(s.run.duration / dt);
}

// The run's length, output and cost (cost_model.hpp), from what j already holds.
nlohmann::json run_info(const nlohmann::json& j, const scene::Scene& s, const ParticleCount& pc, double steps) {
  const CostEstimate cost = estimate_cost(
      {pc.n, steps, pc.phi, s.effects.cohesion != scene::Cohesion::none, s.effects.gas,
       static_cast<double>(s.gas.dem_steps_per_gas_step),
       j.contains("gas") ? static_cast<double>(j["gas"]["cell_count"].get<long long>()) : 0.0});
  return {{"duration_s", s.run.duration},
          {"duration_tau_st", s.run.duration / scene::stokes_time(s)},
          {"steps", steps},
          {"snapshots",
           s.run.snapshot_interval > 0.0 ? std::floor(s.run.duration / s.run.snapshot_interval * (1.0 + 1e-9)) : 1.0},
          {"particle_steps", pc.n * steps},
          {"estimated_core_hours", cost.wall_s / 3600.0},
          {"estimate",
           {{"wall_s", cost.wall_s},
            {"dem_s", cost.dem_s},
            {"mapping_interpolation_s", cost.coupling_s},
            {"gas_s", cost.gas_s},
            {"dem_particle_steps_per_s", cost.dem_particle_steps_per_s},
            {"basis", cost_model_basis()}}}};
}

}  // namespace

nlohmann::json scene_info_json(const scene::Scene& s) {
  nlohmann::json j;
  j["scene"] = {{"name", s.name}, {"file", s.file.string()}, {"hash", fmt::format("{:016x}", s.hash)}};
  const double d = s.material.d;
  j["domain"] = {{"size_m", s.domain.size},
                 {"size_d", {s.domain.size[0] / d, s.domain.size[1] / d, s.domain.size[2] / d}},
                 {"periodic", s.domain.periodic}};
  const ParticleCount pc = add_particles(j, s);
  j["effects"] = {{"gravity", s.effects.gravity},   {"friction", s.effects.friction},
                  {"rotation", s.effects.rotation}, {"cohesion", name_of(s.effects.cohesion)},
                  {"gas", s.effects.gas},           {"pressure_gradient_force", s.effects.pressure_gradient_force}};
  if (s.effects.gas) j["gas"] = gas_info(s);
  const double g_used = add_characteristic(j, s);
  if (s.shear.rate != 0.0) j["shear"] = shear_info(s, pc.phi, g_used);
  const double steps = add_time_step(j, s);
  if (s.effects.gas) {
    const double cfl = j["characteristic"]["v_t"].get<double>() * s.gas.dem_steps_per_gas_step *
                       j["time_step"]["dt"].get<double>() / s.gas.cell_size;
    j["gas"]["cfl_at_v_t"] = cfl;
    if (cfl > coupling::kWarnGasCflAtTerminalVelocity)
      j["warnings"].push_back(fmt::format(
          "the gas CFL number at v_t is {:.3g} with {} DEM steps per gas step (above {:g}): clusters drive the gas "
          "at several v_t, and a run whose gas CFL passes 1 stops as diverged; [gas] coupling_interval = {} halves "
          "the threshold",
          cfl, s.gas.dem_steps_per_gas_step, coupling::kWarnGasCflAtTerminalVelocity,
          std::max(1, static_cast<int>(s.gas.dem_steps_per_gas_step * 0.5 * coupling::kWarnGasCflAtTerminalVelocity / cfl))));
  }
  j["run"] = run_info(j, s, pc, steps);
  return j;
}

std::string scene_info_text(const scene::Scene& s) {
  const auto j = scene_info_json(s);
  std::string t;
  t += fmt::format("scene {}  ({}, hash {})\n", s.name, s.file.string(), j["scene"]["hash"].get<std::string>());
  const auto& sd = j["domain"]["size_d"];
  t += fmt::format("  box            {:.6g} x {:.6g} x {:.6g} d  (periodic)\n", sd[0].get<double>(),
                   sd[1].get<double>(), sd[2].get<double>());
  const bool from_file = s.initial.kind == scene::InitialKind::file;
  t += fmt::format("  particles      {}{:.{}g}  (phi = {:.4g}{}, d = {:g} m, rho_p = {:g} kg/m^3)\n", from_file ? "" : "~",
                   j["particles"]["count"].get<double>(), from_file ? 12 : 4, j["particles"]["phi"].get<double>(),
                   from_file ? ", read from " + s.initial.file.string() : "", s.material.d, s.material.rho_p);
  if (from_file) {
    const auto& o = j["particles"]["largest_overlap"];
    t += fmt::format("  overlaps       largest {:.3g} % of the contact distance, launch speed {:.3g} m/s{}\n",
                     100.0 * o["fraction_of_contact_distance"].get<double>(), o["launch_speed"].get<double>(),
                     s.initial.relax ? " (relaxed before the run: [initial] relax = true)" : "");
  }
  t += fmt::format("  effects        gravity {}, friction {}, rotation {}, cohesion {}, gas {}\n",
                   s.effects.gravity ? "on" : "off", s.effects.friction ? "on" : "off",
                   s.effects.rotation ? "on" : "off", j["effects"]["cohesion"].get<std::string>(),
                   s.effects.gas ? "on" : "off");
  if (j.contains("gas"))
    t += fmt::format("  gas grid       {} cells of {:g} d, {} drag, {} DEM steps per gas step (gas CFL at v_t {:.3g})\n",
                     j["gas"]["cell_count"].get<long long>(), j["gas"]["cell_size_d"].get<double>(),
                     j["gas"]["drag"].get<std::string>(), s.gas.dem_steps_per_gas_step,
                     j["gas"]["cfl_at_v_t"].get<double>());
  const auto& c = j["characteristic"];
  t += fmt::format(
      "  Table 1        tau_p^St = {:.4g} s, v_t = {:.4g} m/s, Fr_p = {:.4g}, Re_p = {:.4g}, St_p = {:.4g}{}\n",
      c["tau_st"].get<double>(), c["v_t"].get<double>(), c["Fr_p"].get<double>(), c["Re_p"].get<double>(),
      c["St_p"].get<double>(),
      s.effects.gravity ? "" : fmt::format(" (at g = {:g}; gravity is off)", c["g_used"].get<double>()));
  if (s.material.A_real > 0.0)
    t += fmt::format("  cohesion       F_coh^max = {:.4g} N, Bo* = {:.4g}\n", c["F_coh_max"].get<double>(),
                     c["Bo"].get<double>());
  if (j.contains("modified_cohesion"))
    t += fmt::format("  modified vdW   theta = {:.5g}, s_min^S = {:.5g} m, s_o = {:.5g} m\n",
                     j["modified_cohesion"]["theta"].get<double>(), j["modified_cohesion"]["s_min_S"].get<double>(),
                     j["modified_cohesion"]["s_o"].get<double>());
  if (j.contains("shear")) {
    const auto& sh = j["shear"];
    t += fmt::format("  shear          gamma_dot = {:.4g} 1/s (u_x = gamma_dot (z - L_z/2), Lees-Edwards faces at "
                     "z = 0, L_z move at -+{:.4g} m/s): {:.4g} / tau_p^St, {:.4g} sqrt(g/d), gamma_dot d = {:.4g} m/s, "
                     "strain {:.4g} over the run{}\n",
                     sh["rate_1_s"].get<double>(), sh["face_speed_m_s"].get<double>(), sh["rate_tau_st"].get<double>(),
                     sh["rate_sqrt_d_over_g"].get<double>(), sh["neighbour_speed_m_s"].get<double>(),
                     sh["strain"].get<double>(), sh.contains("stress_controlled") ? " if it stayed at this rate" : "");
    if (sh.contains("stress_controlled")) {
      const auto& sc = sh["stress_controlled"];
      t += fmt::format("                 stress-controlled: tau_a = {:.4g} Pa drives the faces (plate of {:.4g} kg/m^2, "
                       "tau measured every {} steps); gamma_dot above is the start's, at most {:.4g} 1/s resolved\n",
                       sc["stress_Pa"].get<double>(), sc["plate_mass_kg_m2"].get<double>(),
                       sc["control_interval"].get<std::uint64_t>(), sc["max_rate_1_s"].get<double>());
    }
    if (sh.contains("initial_T"))
      t += fmt::format("                 at the initial T = {:.4g} m^2/s^2: gamma_dot d / sqrt(T) = {:.4g}, inertial "
                       "number I = gamma_dot d / sqrt(p/rho_s) = {:.4g} (p of eq. 3.5)\n",
                       sh["initial_T"].get<double>(), sh["rate_d_over_sqrt_T0"].get<double>(),
                       sh["inertial_number_T0"].get<double>());
  }
  const auto& ts = j["time_step"];
  t += fmt::format(
      "  time step      dt = {:.4g} s ({}); limit {:.4g} s = min(t_c/10, 0.2 t_R), t_c = {:.4g} s at {:g} m/s, "
      "t_R = {:.4g} s\n",
      ts["dt"].get<double>(), ts["rule"].get<std::string>(), ts["stability_limit"].get<double>(),
      ts["hertz_contact_time"].get<double>(), s.time_step.max_impact_speed, ts["rayleigh_time"].get<double>());
  const auto& r = j["run"];
  t += fmt::format("  run            {:.4g} s = {:.4g} tau_p^St, {:.4g} steps, {:g} snapshots\n",
                   r["duration_s"].get<double>(), r["duration_tau_st"].get<double>(), r["steps"].get<double>(),
                   r["snapshots"].get<double>());
  const auto& e = r["estimate"];
  t += fmt::format("  cost estimate  {:.4g} particle-steps ~ {:.3g} core-hours (DEM {:.3g} s at {:.3g} particle-steps/s{})\n",
                   r["particle_steps"].get<double>(), r["estimated_core_hours"].get<double>(),
                   e["dem_s"].get<double>(), e["dem_particle_steps_per_s"].get<double>(),
                   s.effects.gas ? fmt::format(", mapping + interpolation {:.3g} s, gas {:.3g} s",
                                               e["mapping_interpolation_s"].get<double>(), e["gas_s"].get<double>())
                                 : std::string());
  t += "                 " + e["basis"].get<std::string>() + "\n";
  if (j.contains("warnings"))
    for (const auto& w : j["warnings"]) t += "  warning        " + w.get<std::string>() + "\n";
  return t;
}

}  // namespace cgcm::app
