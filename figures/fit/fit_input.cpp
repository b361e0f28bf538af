#include "figures/fit/fit_input.hpp"

#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace cgcm::fit {

namespace fs = std::filesystem;

namespace {

double number(const nlohmann::json& obj, const char* key, const std::string& where) {
  if (!obj.contains(key) || !obj[key].is_number()) {
    throw std::runtime_error(fmt::format("{}: '{}' missing or not a number", where, key));
  }
  return obj[key].get<double>();
}

}  // namespace

FitInput read_index(const fs::path& index_json, double mesh_d) {
  std::ifstream is(index_json);
  if (!is) throw std::runtime_error("cannot read " + index_json.string());
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(is);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(fmt::format("{}: not valid JSON: {}", index_json.string(), e.what()));
  }
  if (!j.contains("runs") || !j["runs"].is_array()) {
    throw std::runtime_error(index_json.string() + ": no 'runs' array (reproduce/profiles/README.md)");
  }
  FitInput in;
  in.index_file = fs::absolute(index_json);
  in.mesh_d = mesh_d;
  const fs::path base = in.index_file.parent_path();
  std::size_t k = 0;
  for (const auto& r : j["runs"]) {
    RunInfo run;
    run.name = r.contains("name") && r["name"].is_string() ? r["name"].get<std::string>() : fmt::format("run{}", k);
    const std::string where = fmt::format("{}: run '{}': case", index_json.string(), run.name);
    if (!r.contains("case") || !r["case"].is_object()) throw std::runtime_error(where + " missing");
    const auto& c = r["case"];
    run.d = number(c, "d", where);
    run.rho_p = number(c, "rho_p", where);
    run.g = number(c, "g", where);
    run.e_p = number(c, "e_p", where);
    run.mu_p = number(c, "mu_p", where);
    run.Bo = number(c, "Bo", where);
    run.cohesive = run.Bo > 0.0;
    if (r.contains("info") && r["info"].contains("characteristic") &&
        r["info"]["characteristic"].contains("F_coh_max") && r["info"]["characteristic"]["F_coh_max"].is_number()) {
      run.F_coh_max = r["info"]["characteristic"]["F_coh_max"].get<double>();
    }
    if (run.cohesive && !(run.F_coh_max > 0.0)) {
      throw std::runtime_error(fmt::format("{}: run '{}' has Bo = {:g} but no info.characteristic.F_coh_max > 0",
                                           index_json.string(), run.name, run.Bo));
    }
    if (r.contains("analysis") && r["analysis"].is_array()) {
      for (const auto& a : r["analysis"]) {
        if (a.contains("mesh_d") && a["mesh_d"].is_number() && a["mesh_d"].get<double>() == mesh_d &&
            a.contains("dir") && a["dir"].is_string()) {
          run.tables = (base / a["dir"].get<std::string>()).lexically_normal();
        }
      }
    }
    if (run.tables.empty()) run.problem = fmt::format("no analysis with mesh_d = {:g}", mesh_d);
    in.runs.push_back(std::move(run));
    ++k;
  }
  return in;
}

PointSet collect_points(const FitInput& in, bool cohesive, const std::string& table, const std::string& y_col,
                        const std::string& se_col, bool require_gamma_dot) {
  PointSet ps;
  ps.source = fmt::format("{}: {} +- {} ({} runs)", table, y_col, se_col, cohesive ? "cohesive" : "non-cohesive");
  for (std::size_t r = 0; r < in.runs.size(); ++r) {
    const RunInfo& run = in.runs[r];
    if (run.cohesive != cohesive) continue;
    ++ps.runs_selected;
    if (run.tables.empty()) {
      ps.problems.push_back(fmt::format("run '{}': {}", run.name, run.problem));
      continue;
    }
    const fs::path file = run.tables / table;
    if (!fs::exists(file)) {
      ps.problems.push_back(fmt::format("run '{}': no {}", run.name, file.string()));
      continue;
    }
    const analysis::CsvTable t = analysis::read_csv_table(file);
    const std::size_t cy = t.column(y_col), cs = t.column(se_col), cphi = t.column("phi"), cT = t.column("T");
    const bool has_rho = t.has_column("rho_s"), has_gd = t.has_column("gamma_dot");
    if (require_gamma_dot && !has_gd) throw std::runtime_error(file.string() + ": no column 'gamma_dot'");
    const std::size_t crho = has_rho ? t.column("rho_s") : 0, cgd = has_gd ? t.column("gamma_dot") : 0;
    bool used = false;
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      const auto& row = t.rows[i];
      Point p;
      p.phi = row[cphi];
      p.T = row[cT];
      p.y = row[cy];
      p.se = row[cs];
      p.rho_s = has_rho && std::isfinite(row[crho]) && row[crho] > 0.0 ? row[crho] : run.rho_p;
      if (has_gd) p.gamma_dot = row[cgd];
      p.run = r;
      p.row = i;
      if (!std::isfinite(p.se) || !(p.se > 0.0)) {
        ++ps.skipped_se;
        continue;
      }
      if (!std::isfinite(p.y) || !std::isfinite(p.phi) || !(p.T > 0.0) || !std::isfinite(p.T) ||
          (require_gamma_dot && !(std::isfinite(p.gamma_dot) && p.gamma_dot > 0.0))) {
        ++ps.skipped_value;
        continue;
      }
      ps.points.push_back(p);
      used = true;
    }
    if (used) ++ps.runs_used;
  }
  return ps;
}

}  // namespace cgcm::fit
