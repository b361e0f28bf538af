#include "figures/profile_index/profile_index.hpp"

#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <stdexcept>

#include "closures/cohesive.hpp"

namespace cgcm::profile {

const AnalysisDir* RunEntry::mesh(double mesh_d) const {
  for (const auto& a : analysis) {
    if (std::abs(a.mesh_d - mesh_d) < 1e-9) return &a;
  }
  return nullptr;
}

closures::Parameters RunEntry::params() const {
  closures::Parameters p;
  if (std::isfinite(c.d)) p.d = c.d;
  if (std::isfinite(c.rho_p)) p.rho_s = c.rho_p;
  if (std::isfinite(c.g)) p.g = c.g;
  p.e_p = c.e_p;
  p.mu_p = c.mu_p;
  p.rho_g = c.rho_g;
  p.mu_g = c.mu_g;
  p.hamaker = c.A_real;
  return p;
}

double RunEntry::F_coh_max() const {
  const auto* ch = info.is_object() && info.contains("characteristic") ? &info["characteristic"] : nullptr;
  if (ch && ch->contains("F_coh_max") && (*ch)["F_coh_max"].is_number()) return (*ch)["F_coh_max"].get<double>();
  return closures::cohesive_force_max(params());
}

fs::path Index::shown(const fs::path& p) const {
  const fs::path rel = fs::absolute(p).lexically_normal().lexically_relative(base);
  return rel.empty() ? p : rel;
}

Index load_index(const fs::path& file) {
  std::ifstream is(file);
  if (!is) throw std::runtime_error("cannot read " + file.string());
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(is);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(file.string() + ": not valid JSON: " + e.what());
  }
  if (!j.is_object() || !j.contains("runs") || !j["runs"].is_array())
    throw std::runtime_error(file.string() + ": no 'runs' array (reproduce/profiles/README.md)");
  Index idx;
  idx.file = fs::absolute(file).lexically_normal();
  idx.base = idx.file.parent_path();
  idx.profile = j.value("profile", "");
  std::size_t k = 0;
  for (const auto& jr : j["runs"]) {
    RunEntry r;
    r.name = jr.contains("name") && jr["name"].is_string() ? jr["name"].get<std::string>() : fmt::format("run{}", k);
    const std::string where = fmt::format("{}: run '{}': case", file.string(), r.name);
    if (!jr.contains("case") || !jr["case"].is_object()) throw std::runtime_error(where + " missing");
    const auto& c = jr["case"];
    const auto num = [&](const char* key, double& v, bool required) {
      if (!c.contains(key)) {
        if (required) throw std::runtime_error(fmt::format("{}: '{}' missing or not a number", where, key));
        return;
      }
      if (!c[key].is_number()) throw std::runtime_error(fmt::format("{}: '{}' missing or not a number", where, key));
      v = c[key].get<double>();
    };
    num("d", r.c.d, true);
    num("rho_p", r.c.rho_p, true);
    num("g", r.c.g, true);
    num("e_p", r.c.e_p, true);
    num("mu_p", r.c.mu_p, true);
    num("Bo", r.c.Bo, true);
    num("Fr_p", r.c.Fr_p, true);
    num("phi_mean", r.c.phi_mean, true);
    num("v_t", r.c.v_t, true);
    num("tau_st", r.c.tau_st, false);
    num("A_real", r.c.A_real, false);
    num("mu_g", r.c.mu_g, false);
    num("rho_g", r.c.rho_g, false);
    r.c.drag = c.value("drag", std::string("wen_yu"));
    r.c.cohesion = c.value("cohesion", std::string("off"));
    r.info = jr.value("info", nlohmann::json::object());
    r.run_dir = (idx.base / jr.value("run_dir", "")).lexically_normal();
    r.run_dir_shown = idx.shown(r.run_dir);
    if (jr.contains("analysis")) {
      for (const auto& a : jr["analysis"]) {
        if (!a.contains("dir") || !a["dir"].is_string())
          throw std::runtime_error(fmt::format("{}: run '{}': analysis entry without \"dir\"", file.string(), r.name));
        r.analysis.push_back({a.value("mesh_d", 3.0), (idx.base / a["dir"].get<std::string>()).lexically_normal()});
      }
    }
    idx.runs.push_back(std::move(r));
    ++k;
  }
  return idx;
}

}  // namespace cgcm::profile
