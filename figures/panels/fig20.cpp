// Figure 20 (appendix C): p/(rho_s T) vs phi for the mapping meshes of one run (Fr_p = 65,
// <phi> = 0.1; 3, 4, 5 d), Lun et al. (1984) dashed. Source: pressure.csv of each mesh.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>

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
  // Per mesh and phi bin (i_phi: the same phi axis on every mesh): the T-weighted mean of
  // r = p/(rho_s T H_Lun). Only phi >= kPhiMin enters the check: below, a 3 d cell holds fewer
  // than ~5 particles (51.6 phi), where T carries its O(1/N) low bias (appendix C asks ~10).
  constexpr double kPhiMin = 0.1;
  std::vector<std::pair<double, std::map<long, Mean>>> dev;  // mesh -> i_phi -> mean r
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    const CsvTable* t = ctx.table(r, meshes[k].mesh_d, "pressure.csv");
    if (!t) continue;
    for (const auto& m : source_meta(r, meshes[k].mesh_d, "pressure.csv", *t)) p.data.meta.push_back(m);
    std::map<long, std::pair<std::vector<double>, std::vector<double>>> by_phi;
    for (std::size_t i = 0; i < t->rows.size(); ++i) {
      const double phi = at(*t, i, "phi");
      p.data.rows.push_back({static_cast<double>(k), meshes[k].mesh_d, phi, at(*t, i, "p_over_rho_s_T"),
                             at(*t, i, "p_over_rho_s_T_se")});
      if (!(phi >= kPhiMin)) continue;
      const double H = closures::lun1984::pressure(phi, 1.0, pr) / pr.rho_s;
      auto& [v, se] = by_phi[std::lround(at(*t, i, "i_phi"))];
      v.push_back(at(*t, i, "p_over_rho_s_T") / H), se.push_back(at(*t, i, "p_over_rho_s_T_se") / H);
    }
    std::map<long, Mean> means;
    for (const auto& [i_phi, vs] : by_phi) means[i_phi] = weighted_mean(vs.first, vs.second);
    dev.push_back({meshes[k].mesh_d, std::move(means)});
    p.series.push_back({false, "phi", "p_over_rho_s_T", "p_over_rho_s_T_se", static_cast<double>(k),
                        fmt::format("mesh {:g} d", meshes[k].mesh_d), "points", static_cast<int>(k) + 1});
  }
  p.curves = curve_table("Fig. 20 dashed: Lun et al. (1984) p/(rho_s T)", {"phi", "1"}, {"p_over_rho_s_T", "1"});
  add_curve(*p.curves, 0, grid(0.01, 0.6, 120, false),
            [&](double f) { return closures::lun1984::pressure(f, 1.0, pr) / pr.rho_s; });
  p.series.push_back({true, "phi", "p_over_rho_s_T", "", 0, "Lun et al. (1984)", "dashed", 0});
  const std::string claim = "the discrepancy from Lun et al. (1984) grows with the mapping mesh size: a larger cell "
                            "counts more mesoscale velocity variation as T, so p/(rho_s T) falls (appendix C)";
  const std::string tol = fmt::format(
      "over the phi bins (phi >= {:g}) present on both meshes, the weighted mean of r_small - r_large, r = "
      "p/(rho_s T H_Lun) T-averaged per phi bin, exceeds 3 se from the smallest to the largest mesh and is not "
      "below -2 se between neighbouring meshes (matched phi bins: the meshes sample different phi ranges)",
      kPhiMin);
  // weighted mean over the phi bins both meshes hold of r_a - r_b
  const auto drop = [](const std::map<long, Mean>& a, const std::map<long, Mean>& b) {
    std::vector<double> d, se;
    for (const auto& [i_phi, ma] : a) {
      const auto it = b.find(i_phi);
      if (it == b.end() || !std::isfinite(ma.se) || !std::isfinite(it->second.se)) continue;
      d.push_back(ma.value - it->second.value);
      se.push_back(std::hypot(ma.se, it->second.se));
    }
    return weighted_mean(d, se);
  };
  if (dev.size() < 2) {
    res.checks.push_back(not_enough("fig20", "trend_with_mesh", claim, tol,
                                    fmt::format("{} mapping mesh(es) analysed (needs >= 2)", dev.size())));
  } else {
    Check c{"fig20", "trend_with_mesh", claim, tol};
    bool mono = true;
    std::string det;
    for (std::size_t k = 1; k < dev.size(); ++k) {
      const Mean m = drop(dev[k - 1].second, dev[k].second);
      det += fmt::format("r({:g} d) - r({:g} d) = {:.3f} +- {:.3f} over {} phi bins; ", dev[k - 1].first, dev[k].first,
                         m.value, m.se, m.n);
      if (m.n > 0 && m.value < -2 * m.se) mono = false;
    }
    const Mean all = drop(dev.front().second, dev.back().second);
    det += fmt::format("smallest - largest: {:.3f} +- {:.3f} over {} phi bins", all.value, all.se, all.n);
    c.statistic = all.value;
    c.threshold = 3 * all.se;
    if (all.n == 0 || !std::isfinite(all.se)) {
      c.status = Status::not_enough_data;
    } else {
      c.status = mono && all.value > 3 * all.se ? Status::pass : Status::fail;
    }
    c.detail = det;
    res.checks.push_back(c);
  }
  res.panels.push_back(std::move(p));
  return res;
}

}  // namespace cgcm::figures
