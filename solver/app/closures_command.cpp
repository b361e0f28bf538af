#include "solver/app/closures_command.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>

#include "closures/evaluate.hpp"
#include "solver/scene/did_you_mean.hpp"

namespace cgcm::app {

namespace {

using closures::Parameters;
using closures::State;

struct NumericKey {
  const char* key;
  double State::*state_member;  // exactly one of the two members is set
  double Parameters::*param_member;
  const char* help;
};

// Keys of `cgcm closures`: the state, Table 1 material/gas properties, Table 2 coefficients.
const NumericKey kKeys[] = {
    {"phi", &State::phi, nullptr, "particle volume fraction [-], [0, phi_c)"},
    {"T", &State::T, nullptr, "granular temperature [m^2/s^2], >= 0"},
    {"divu", &State::div_us, nullptr, "rate of dilation div u_s [1/s] (< 0 compaction)"},
    {"gammadot", &State::gamma_dot, nullptr, "shear rate sqrt(2 S:S) [1/s], >= 0"},
    {"d", nullptr, &Parameters::d, "particle diameter [m] (75e-6)"},
    {"rho_s", nullptr, &Parameters::rho_s, "particle density [kg/m^3] (1500)"},
    {"e_p", nullptr, &Parameters::e_p, "restitution coefficient (0.9), (0, 1]"},
    {"mu_p", nullptr, &Parameters::mu_p, "sliding friction coefficient (0.5)"},
    {"g", nullptr, &Parameters::g, "|gravity| [m/s^2] (9.81)"},
    {"A", nullptr, &Parameters::hamaker, "real Hamaker constant A^R [J] (0: non-cohesive)"},
    {"s_min", nullptr, &Parameters::s_min, "minimum separation s_min^R [m] (1e-9)"},
    {"rho_g", nullptr, &Parameters::rho_g, "gas density [kg/m^3] (1.3)"},
    {"mu_g", nullptr, &Parameters::mu_g, "gas viscosity [Pa s] (1.8e-5)"},
    {"phi_c", nullptr, &Parameters::phi_c, "jamming volume fraction (0.61)"},
    {"alpha_g0", nullptr, &Parameters::alpha_g0, "eq. (3.6) (0.58)"},
    {"alpha_mub_com", nullptr, &Parameters::alpha_mub_com, "eq. (3.8), compaction (1.5)"},
    {"alpha_mub_dil", nullptr, &Parameters::alpha_mub_dil, "eq. (3.8), dilation (1)"},
    {"alpha_mus_g", nullptr, &Parameters::alpha_mus_g, "eq. (3.12) (8)"},
    {"alpha_0", nullptr, &Parameters::alpha_0, "eq. (3.10) (1.6)"},
    {"alpha_Ju", nullptr, &Parameters::alpha_Ju, "eq. (3.19) (3.5)"},
    {"alpha_Jg", nullptr, &Parameters::alpha_Jg, "eq. (3.22) (45)"},
    {"alpha_coh1", nullptr, &Parameters::alpha_coh1, "eq. (3.26) (3e-3)"},
    {"alpha_coh2", nullptr, &Parameters::alpha_coh2, "eq. (3.27) (3.4e-3)"},
    {"phi_a", nullptr, &Parameters::phi_a, "eq. (3.27) (0.2)"},
    {"alpha_w", nullptr, &Parameters::alpha_w, "fluidity argument (14)"},
    {"alpha_coh3", nullptr, &Parameters::alpha_coh3, "Table 2 PTE balance (1.2)"},
    {"alpha_e", nullptr, &Parameters::alpha_e, "eq. (3.33) (1e-7)"},
    {"jamming_margin", nullptr, &Parameters::jamming_margin, "phi is capped at phi_c - margin (1e-4)"},
};

std::vector<std::string> all_key_names() {
  std::vector<std::string> names;
  for (const auto& k : kKeys) names.emplace_back(k.key);
  names.emplace_back("jamming");
  names.emplace_back("pte_form");
  return names;
}

double parse_number(const std::string& key, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
    throw std::invalid_argument("cgcm closures: " + key + "=" + text + ": expected a finite number");
  }
  return v;
}

}  // namespace

std::string closures_keys_help() {
  std::string s = "Keys (key=value, SI units):\n";
  for (const auto& k : kKeys)
    s += "  " + std::string(k.key) + std::string(16 - std::string(k.key).size(), ' ') + k.help + "\n";
  s += "  jamming         cap (default) | reject: phi >= phi_c\n";
  s += "  pte_form        table2 (default) | eq334: cohesive PTE balance (errata #5)\n";
  return s;
}

nlohmann::json closures_json(const std::vector<std::string>& assignments) {
  State state;
  Parameters params;
  std::map<std::string, std::string> seen;
  for (const std::string& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw std::invalid_argument("cgcm closures: '" + a + "' is not key=value (e.g. phi=0.3 T=1e-3)");
    }
    const std::string key = a.substr(0, eq), value = a.substr(eq + 1);
    if (!seen.emplace(key, value).second) throw std::invalid_argument("cgcm closures: key '" + key + "' given twice");
    if (key == "jamming") {
      if (value == "cap")
        params.jamming_rule = closures::JammingRule::cap;
      else if (value == "reject")
        params.jamming_rule = closures::JammingRule::reject;
      else
        throw std::invalid_argument("cgcm closures: jamming=" + value + ": allowed values are cap, reject");
      continue;
    }
    if (key == "pte_form") {
      if (value == "table2")
        params.cohesive_pte_form = closures::CohesivePteForm::table2;
      else if (value == "eq334")
        params.cohesive_pte_form = closures::CohesivePteForm::eq334;
      else
        throw std::invalid_argument("cgcm closures: pte_form=" + value + ": allowed values are table2, eq334");
      continue;
    }
    const NumericKey* found = nullptr;
    for (const auto& k : kKeys) {
      if (key == k.key) found = &k;
    }
    if (found == nullptr) {
      const std::string near = scene::closest_match(key, all_key_names());
      throw std::invalid_argument("cgcm closures: unknown key '" + key + "'" +
                                  (near.empty() ? std::string() : " (did you mean '" + near + "'?)") +
                                  "; `cgcm closures --help` lists the keys");
    }
    const double v = parse_number(key, value);
    if (found->state_member != nullptr)
      state.*(found->state_member) = v;
    else
      params.*(found->param_member) = v;
  }

  const auto quantities = closures::evaluate_all(state, params);  // validates
  nlohmann::json out;
  out["state"] = {{"phi", state.phi}, {"T", state.T}, {"divu", state.div_us}, {"gammadot", state.gamma_dot}};
  nlohmann::json& par = out["parameters"];
  for (const auto& k : kKeys) {
    if (k.param_member != nullptr) par[k.key] = params.*(k.param_member);
  }
  par["jamming"] = params.jamming_rule == closures::JammingRule::cap ? "cap" : "reject";
  par["pte_form"] = params.cohesive_pte_form == closures::CohesivePteForm::table2 ? "table2" : "eq334";
  nlohmann::json& q = out["quantities"];
  nlohmann::json& units = out["units"];
  nlohmann::json& sources = out["sources"];
  for (const auto& x : quantities) {
    const std::string name(x.name);
    // JSON has no infinity: +inf (documented cases: mu_s_coh at gammadot = 0 with a yield
    // stress, x when tau_y = 0) is written as null.
    q[name] = std::isfinite(x.value) ? nlohmann::json(x.value) : nlohmann::json(nullptr);
    units[name] = x.unit;
    sources[name] = x.source;
  }
  return out;
}

void register_closures_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("closures", "Evaluate every closure of Table 2 at a state; prints one JSON object");
  auto assignments = std::make_shared<std::vector<std::string>>();
  cmd->add_option("assignments", *assignments, "key=value pairs, e.g. phi=0.3 T=1e-3 divu=0 gammadot=10 A=1e-18");
  cmd->footer(closures_keys_help());
  cmd->callback([assignments] { std::cout << closures_json(*assignments).dump(2) << "\n"; });
}

}  // namespace cgcm::app
