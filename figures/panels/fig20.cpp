// Figure 20 (appendix C): p/(rho_s T) vs phi for the mapping meshes of one run (Fr_p = 65,
// <phi> = 0.1; 3, 4, 5 d), Lun et al. (1984) dashed. Source: pressure.csv of each mesh.
#include <algorithm>
#include <fmt/format.h>

#include "closures/lun1984.hpp"
#include "figures/panels/figures.hpp"
#include "figures/panels/helpers.hpp"

namespace cgcm::figures {

FigureResult figure_20(const Context& ctx) {
  FigureResult res;
  const Selector s = non_cohesive(65.0, 0.1);
  const auto runs = ctx.select(s);
  if (runs.empty()) {
    res.skipped.push_back(skipped_msg("fig20", s));
    return res;
  }
  const RunEntry& r = *runs.front();
  const auto pr = r.params();
  Panel p = make_panel("fig20", "Fig. 20: pressure scaled by granular temperature vs phi for mapping mesh sizes",
                       {{"mesh_d", "1"}, {"phi", "1"}, {"p_over_rho_s_T", "1"}, {"p_over_rho_s_T_se", "1"}}, "phi",
                       "p / (rho_s T)", false, true);
  std::vector<AnalysisDir> meshes = r.analysis;
  std::sort(meshes.begin(), meshes.end(), [](const auto& a, const auto& b) { return a.mesh_d < b.mesh_d; });
  std::vector<std::pair<double, Mean>> dev;  // mesh -> mean of p/(rho_s T H_Lun)
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    const CsvTable* t = ctx.table(r, meshes[k].mesh_d, "pressure.csv");
    if (!t) continue;
    for (const auto& m : source_meta(r, meshes[k].mesh_d, "pressure.csv", *t)) p.data.meta.push_back(m);
    std::vector<double> v, se;
    for (std::size_t i = 0; i < t->rows.size(); ++i) {
      const double phi = at(*t, i, "phi");
      p.data.rows.push_back({static_cast<double>(k), meshes[k].mesh_d, phi, at(*t, i, "p_over_rho_s_T"),
                             at(*t, i, "p_over_rho_s_T_se")});
      const double H = closures::lun1984::pressure(phi, 1.0, pr) / pr.rho_s;
      v.push_back(at(*t, i, "p_over_rho_s_T") / H), se.push_back(at(*t, i, "p_over_rho_s_T_se") / H);
    }
    dev.push_back({meshes[k].mesh_d, weighted_mean(v, se)});
    p.series.push_back({false, "phi", "p_over_rho_s_T", "p_over_rho_s_T_se", static_cast<double>(k),
                        fmt::format("mesh {:g} d", meshes[k].mesh_d), "points", static_cast<int>(k) + 1});
  }
  p.curves = curve_table("Fig. 20 dashed: Lun et al. (1984) p/(rho_s T)", {"phi", "1"}, {"p_over_rho_s_T", "1"});
  add_curve(*p.curves, 0, grid(0.01, 0.6, 120, false),
            [&](double f) { return closures::lun1984::pressure(f, 1.0, pr) / pr.rho_s; });
  p.series.push_back({true, "phi", "p_over_rho_s_T", "", 0, "Lun et al. (1984)", "dashed", 0});
  const std::string claim = "the discrepancy from Lun et al. (1984) grows with the mapping mesh size";
  const std::string tol = "|mean(p/(rho_s T H_Lun)) - 1| does not fall (beyond 2 se) from one mesh to the next larger, "
                          "and the largest mesh's exceeds the smallest's by > 3 se (weighted means over all bins)";
  if (dev.size() < 2) {
    res.checks.push_back(not_enough("fig20", "trend_with_mesh", claim, tol,
                                    fmt::format("{} mapping mesh(es) analysed (needs >= 2)", dev.size())));
  } else {
    Check c{"fig20", "trend_with_mesh", claim, tol};
    bool mono = true;
    std::string det;
    for (std::size_t k = 0; k < dev.size(); ++k) {
      det += fmt::format("mesh {:g} d: {:.3f} +- {:.3f}; ", dev[k].first, dev[k].second.value, dev[k].second.se);
      if (k > 0) {
        const double a = std::abs(dev[k - 1].second.value - 1), b = std::abs(dev[k].second.value - 1);
        if (b < a - 2 * std::hypot(dev[k - 1].second.se, dev[k].second.se)) mono = false;
      }
    }
    const double first = std::abs(dev.front().second.value - 1), last = std::abs(dev.back().second.value - 1);
    const double se = std::hypot(dev.front().second.se, dev.back().second.se);
    c.statistic = last - first;
    c.threshold = 3 * se;
    c.status = mono && std::isfinite(se) && last - first > 3 * se ? Status::pass : Status::fail;
    if (!std::isfinite(se)) c.status = Status::not_enough_data;
    c.detail = det;
    res.checks.push_back(c);
  }
  res.panels.push_back(std::move(p));
  return res;
}

}  // namespace cgcm::figures
