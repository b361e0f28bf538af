#include "solver/app/info_command.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>

#include "solver/app/decomposition_info.hpp"
#include "solver/app/scene_info.hpp"
#include "solver/physics/characteristic_scales.hpp"
#include "solver/scene/scene_error.hpp"
#include "solver/scene/scene_reader.hpp"

namespace cgcm::app {

namespace {

using physics::PrintedValue;

struct Row {
  const char* key;
  const char* label;
  const char* unit;
  double physics::CharacteristicScales::*computed;
  std::optional<PrintedValue> physics::Table1Case::*printed;
};

const Row kRows[] = {
    {"tau_st", "tau_p^St", "s", &physics::CharacteristicScales::tau_st, &physics::Table1Case::tau_st},
    {"v_t", "v_t", "m/s", &physics::CharacteristicScales::v_t, &physics::Table1Case::v_t},
    {"Fr_p", "Fr_p", "-", &physics::CharacteristicScales::froude, &physics::Table1Case::froude},
    {"Re_p", "Re_p", "-", &physics::CharacteristicScales::reynolds, &physics::Table1Case::reynolds},
    {"St_p", "St_p", "-", &physics::CharacteristicScales::stokes, &physics::Table1Case::stokes},
    {"Bo", "Bo*", "-", &physics::CharacteristicScales::bond, &physics::Table1Case::bond},
};

}  // namespace

nlohmann::json table1_json() {
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& c : physics::table1_cases()) {
    const auto s = physics::characteristic_scales(c.inputs);
    nlohmann::json j;
    j["name"] = c.name;
    j["description"] = c.description;
    j["inputs"] = {{"d", c.inputs.d},         {"rho_p", c.inputs.rho_p}, {"g", c.inputs.g},
                   {"rho_g", c.inputs.rho_g}, {"mu_g", c.inputs.mu_g},   {"A", c.inputs.hamaker},
                   {"s_min", c.inputs.s_min}};
    j["computed"] = {{"m_p", s.particle_mass}, {"F_coh_max", s.f_coh_max}};
    for (const auto& r : kRows) {
      j["computed"][r.key] = s.*(r.computed);
      if (const auto& pv = c.*(r.printed)) {
        j["printed"][r.key] = pv->value;
        if (pv->erratum != 0) j["errata"][r.key] = fmt::format("#{}: {}", pv->erratum, pv->note);
      }
    }
    cases.push_back(std::move(j));
  }
  const auto& coh = physics::table1_modified_cohesion();
  const auto m = physics::solve_modified_cohesion(coh.inputs);
  nlohmann::json out;
  out["table1"] = std::move(cases);
  out["modified_cohesion"] = {{"inputs",
                               {{"Y_R", coh.inputs.young_real},
                                {"Y_S", coh.inputs.young_soft},
                                {"s_min_R", coh.inputs.s_min_real},
                                {"d", coh.inputs.r_i + coh.inputs.r_k}}},
                              {"computed", {{"theta", m.theta}, {"s_min_S", m.s_min_soft}, {"s_o", m.s_o}}},
                              {"printed", {{"s_min_S", coh.s_min_soft.value}, {"s_o", coh.s_o.value}}}};
  return out;
}

std::string table1_text() {
  std::string s = "Table 1 characteristic quantities (computed by cgcm; printed value of the paper in brackets)\n";
  for (const auto& c : physics::table1_cases()) {
    const auto sc = physics::characteristic_scales(c.inputs);
    s += fmt::format("\n{}  ({})\n", c.name, c.description);
    for (const auto& r : kRows) {
      const double v = sc.*(r.computed);
      if (v == 0.0 && !(c.*(r.printed))) continue;
      s += fmt::format("  {:<9} = {:>12.5g} {:<4}", r.label, v, r.unit);
      if (const auto& pv = c.*(r.printed)) {
        s += fmt::format(" [{:g}]", pv->value);
        if (pv->erratum != 0) s += fmt::format("  errata #{}: {}", pv->erratum, pv->note);
      }
      s += "\n";
    }
  }
  const auto& coh = physics::table1_modified_cohesion();
  const auto m = physics::solve_modified_cohesion(coh.inputs);
  s += fmt::format(
      "\nModified cohesion model, eqs. (2.11)-(2.12), Y^R = {:g} Pa, Y^S = {:g} Pa, s_min^R = {:g} m, d = {:g} m\n"
      "  theta     = {:>12.5g}\n  s_min^S   = {:>12.5g} m    [{:g}]\n  s_o       = {:>12.5g} m    [{:g}]\n",
      coh.inputs.young_real, coh.inputs.young_soft, coh.inputs.s_min_real, coh.inputs.r_i + coh.inputs.r_k, m.theta,
      m.s_min_soft, coh.s_min_soft.value, m.s_o, coh.s_o.value);
  return s;
}

void register_info_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("info",
                         "Without SCENE: Table 1's characteristic quantities computed by cgcm. With SCENE: what "
                         "the scene simulates (Table 1 quantities, time step, particles, cells) and its cost");
  auto json = std::make_shared<bool>(false);
  auto scene_file = std::make_shared<std::string>();
  auto overrides = std::make_shared<std::vector<std::string>>();
  cmd->add_option("scene", *scene_file, "scene file (TOML)");
  cmd->add_option("--set", *overrides, "override a scene key: table.key=value (repeatable)");
  cmd->add_flag("--json", *json, "machine-readable output");
  auto ranks = std::make_shared<int>(0);
  cmd->add_option("--ranks", *ranks,
                  "with SCENE: how N MPI processes would split it (processor grid, per-rank particles, ghosts, "
                  "gas cells, halo messages and bytes per step)")
      ->check(CLI::PositiveNumber);
  auto from = std::make_shared<std::string>();
  cmd->add_option("--from", *from,
                  "with --ranks: measure the load imbalance on a run's snapshots (RUN_DIR or one snapshot .h5), "
                  "with even cut planes and with the planes along z balanced");
  cmd->callback([json, scene_file, overrides, ranks, from] {
    if (scene_file->empty()) {
      std::cout << (*json ? table1_json().dump(2) + "\n" : table1_text());
      return;
    }
    const auto s = scene::read_scene(*scene_file, *overrides);
    // The report solves for Table 1's v_t and (kind = "file") builds the DEM system; a scene
    // valid key by key can still have no solution there, and the message must say which file.
    std::string report;
    try {
      if (*json) {
        nlohmann::json j = scene_info_json(s);
        if (*ranks > 0) j["decomposition"] = decomposition_json(s, *ranks, from->empty() ? std::vector<std::filesystem::path>{} : snapshot_files(*from));
        report = j.dump(2) + "\n";
      } else {
        report = scene_info_text(s);
        if (*ranks > 0)
          report += decomposition_text(decomposition_json(
              s, *ranks, from->empty() ? std::vector<std::filesystem::path>{} : snapshot_files(*from)));
      }
    } catch (const scene::SceneError&) {
      throw;
    } catch (const std::exception& e) {
      throw scene::SceneError(fmt::format("{}: {}{}", s.file.string(), e.what(),
                                          s.initial.kind == scene::InitialKind::file
                                              ? " (particle file " + s.initial.file.string() + ")"
                                              : std::string()));
    }
    std::cout << report;
  });
}

}  // namespace cgcm::app
