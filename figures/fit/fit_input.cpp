#include "figures/fit/fit_input.hpp"

#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "figures/profile_index/profile_index.hpp"

namespace cgcm::fit {

namespace fs = std::filesystem;

FitInput read_index(const fs::path& index_json, double mesh_d) {
  const profile::Index idx = profile::load_index(index_json);
  FitInput in;
  in.index_file = idx.file;
  in.profile = idx.profile;
  in.mesh_d = mesh_d;
  for (const profile::RunEntry& e : idx.runs) {
    RunInfo run;
    run.name = e.name;
    run.d = e.c.d;
    run.rho_p = e.c.rho_p;
    run.g = e.c.g;
    run.e_p = e.c.e_p;
    run.mu_p = e.c.mu_p;
    run.Bo = e.c.Bo;
    run.cohesive = run.Bo > 0.0;
    const auto* ch = e.info.contains("characteristic") ? &e.info["characteristic"] : nullptr;
    if (ch && ch->contains("F_coh_max") && (*ch)["F_coh_max"].is_number()) run.F_coh_max = (*ch)["F_coh_max"].get<double>();
    if (run.cohesive && !(run.F_coh_max > 0.0)) {
      throw std::runtime_error(fmt::format("{}: run '{}' has Bo = {:g} but no info.characteristic.F_coh_max > 0",
                                           index_json.string(), run.name, run.Bo));
    }
    if (const profile::AnalysisDir* a = e.mesh(mesh_d)) run.tables = a->dir;
    if (run.tables.empty()) run.problem = fmt::format("no analysis with mesh_d = {:g}", mesh_d);
    in.runs.push_back(std::move(run));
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
