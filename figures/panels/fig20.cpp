// Figure 20 (appendix C): p/(rho_s T) vs phi for the mapping meshes of one run (Fr_p = 65,
// <phi> = 0.1; 3, 4, 5 d), Lun et al. (1984) dashed. Source: pressure.csv of each mesh (the
// panel) and pressure_per_snapshot.csv (the check: paired differences, mesh_pairs.hpp).
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>

#include "closures/lun1984.hpp"
#include "figures/panels/figures.hpp"
#include "figures/panels/helpers.hpp"
#include "figures/panels/mesh_pairs.hpp"

namespace cgcm::figures {

namespace {

// Only phi >= kPhiMin enters the check: below, a 3 d cell holds fewer than ~5 particles
// (51.6 phi), where T carries its O(1/N) low bias (appendix C asks ~10).
constexpr double kPhiMin = 0.1;

// What the meshes of the run give: the panel rows (series = mesh index), per mesh with a
// pressure.csv the ratio r per phi bin and snapshot, and the meshes without pressure_per_snapshot.csv.
struct MeshTables {
  std::vector<MeshSnapshots> dev;
  std::vector<std::string> lacking;
  std::size_t n_meshes = 0;
};
template <class HFn>
MeshTables mesh_tables(const Context& ctx, const RunEntry& r, const std::vector<AnalysisDir>& meshes, Panel& p,
                       const HFn& H) {
  MeshTables out;
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    const CsvTable* t = ctx.table(r, meshes[k].mesh_d, "pressure.csv");
    if (!t) continue;
    ++out.n_meshes;
    for (const auto& m : source_meta(r, meshes[k].mesh_d, "pressure.csv", *t)) p.data.meta.push_back(m);
    for (std::size_t i = 0; i < t->rows.size(); ++i) {
      p.data.rows.push_back({static_cast<double>(k), meshes[k].mesh_d, at(*t, i, "phi"), at(*t, i, "p_over_rho_s_T"),
                             at(*t, i, "p_over_rho_s_T_se")});
    }
    p.series.push_back({false, "phi", "p_over_rho_s_T", "p_over_rho_s_T_se", static_cast<double>(k),
                        fmt::format("mesh {:g} d", meshes[k].mesh_d), "points", static_cast<int>(k) + 1});
    if (const CsvTable* ps = ctx.table(r, meshes[k].mesh_d, "pressure_per_snapshot.csv")) {
      out.dev.push_back(mesh_snapshots(*t, *ps, H, kPhiMin, meshes[k].mesh_d));
    } else {
      out.lacking.push_back(fmt::format("{:g} d", meshes[k].mesh_d));
    }
  }
  return out;
}

// The check's tolerance: the paired statistic and its pass rule.
std::string trend_tolerance(double phi_min) {
  return fmt::format(
      "paired per-snapshot differences (pressure_per_snapshot.csv; the meshes analyse the same snapshots): per "
      "snapshot and phi bin (phi >= {:g}), r = p/(rho_s T H_Lun) averaged over the T bins weighted by their cell "
      "counts; d = r(smaller mesh) - r(larger mesh) of the same snapshot; per phi bin the mean of d over the "
      "snapshots both meshes hold, combined over the phi bins with weights = cell count (the smaller of the two "
      "meshes'), se from the per-snapshot residuals of that weighted mean (the covariance between phi bins of a "
      "snapshot kept), times sqrt((1 + rho1)/(1 - rho1)) when their lag-1 autocorrelation rho1 exceeds 2/sqrt(n); "
      "pass: smallest - largest mesh > 3 se and no neighbouring pair below -2 se",
      phi_min);
}

// One pair of meshes, for the check's detail.
std::string describe(const PairedDifference& m, double da, double db) {
  double cmin = nan, cmax = nan;
  for (const PhiPair& b : m.bins) {
    if (!std::isfinite(b.corr)) continue;
    cmin = std::isfinite(cmin) ? std::min(cmin, b.corr) : b.corr;
    cmax = std::isfinite(cmax) ? std::max(cmax, b.corr) : b.corr;
  }
  return fmt::format("r({:g} d) - r({:g} d) = {:.4f} +- {:.4f} (paired; unpaired se {:.4f}) over {} phi bins and {} "
                     "snapshots, between-mesh correlation {:.2f} to {:.2f}, lag-1 autocorrelation {:.2f} (se x {:.2f})",
                     da, db, m.value, m.se, m.se_unpaired, m.bins.size(), m.n_snapshots, cmin, cmax, m.lag1,
                     m.se_factor);
}

// The meshes lack pressure_per_snapshot.csv (older tables): the paired statistic cannot be
// formed, and the unpaired one is not a substitute (it overstates the se of the difference).
Check missing_snapshot_tables(const std::vector<std::string>& lacking, const std::string& claim,
                              const std::string& tol) {
  std::string names;
  for (const auto& l : lacking) names += (names.empty() ? "" : ", ") + l;
  // (by hand, not not_enough(): the missing piece is a table of these runs, not a profile)
  Check c{"fig20", "trend_with_mesh", claim, tol};
  c.status = Status::not_enough_data;
  c.detail = fmt::format("pressure_per_snapshot.csv is needed on every mesh for the paired per-snapshot "
                         "differences and is missing on mesh {} (tables of an older cgcm-analyze: analyse again)",
                         names);
  return c;
}

// The trend: neighbouring meshes never reversed beyond 2 se, smallest - largest above 3 se.
Check trend_check(const std::vector<MeshSnapshots>& dev, const std::string& claim, const std::string& tol) {
  Check c{"fig20", "trend_with_mesh", claim, tol};
  bool mono = true;
  std::string det, problem;
  for (std::size_t k = 1; k < dev.size(); ++k) {
    const PairedDifference m = paired_difference(dev[k - 1], dev[k]);
    if (!m.problem.empty()) problem = m.problem;
    det += describe(m, dev[k - 1].mesh_d, dev[k].mesh_d) + "; ";
    if (!m.bins.empty() && m.value < -2 * m.se) mono = false;
  }
  const PairedDifference all = paired_difference(dev.front(), dev.back());
  if (!all.problem.empty()) problem = all.problem;
  det += "smallest - largest: " + describe(all, dev.front().mesh_d, dev.back().mesh_d);
  c.statistic = all.value;
  c.threshold = 3 * all.se;
  if (!problem.empty()) {
    c.status = Status::not_enough_data;
    det = problem;
  } else if (all.bins.empty() || !std::isfinite(all.se)) {
    c.status = Status::not_enough_data;
  } else {
    c.status = mono && all.value > 3 * all.se ? Status::pass : Status::fail;
  }
  c.detail = det;
  return c;
}

}  // namespace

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
  const auto H = [&](double phi) { return closures::lun1984::pressure(phi, 1.0, pr) / pr.rho_s; };
  const MeshTables mt = mesh_tables(ctx, r, meshes, p, H);
  p.curves = curve_table("Fig. 20 dashed: Lun et al. (1984) p/(rho_s T)", {"phi", "1"}, {"p_over_rho_s_T", "1"});
  add_curve(*p.curves, 0, grid(0.01, 0.6, 120, false), H);
  p.series.push_back({true, "phi", "p_over_rho_s_T", "", 0, "Lun et al. (1984)", "dashed", 0});
  const std::string claim = "the discrepancy from Lun et al. (1984) grows with the mapping mesh size: a larger cell "
                            "counts more mesoscale velocity variation as T, so p/(rho_s T) falls (appendix C)";
  // The meshes bin the same snapshots: paired per-snapshot differences (mesh_pairs.hpp), not
  // the two bin se as if independent (measured between-mesh correlation 0.16-0.75, issue 16).
  const std::string tol = trend_tolerance(kPhiMin);
  if (mt.n_meshes < 2) {
    res.checks.push_back(not_enough("fig20", "trend_with_mesh", claim, tol,
                                    fmt::format("{} mapping mesh(es) analysed (needs >= 2)", mt.n_meshes)));
  } else if (!mt.lacking.empty()) {
    res.checks.push_back(missing_snapshot_tables(mt.lacking, claim, tol));
  } else {
    res.checks.push_back(trend_check(mt.dev, claim, tol));
  }
  res.panels.push_back(std::move(p));
  return res;
}

}  // namespace cgcm::figures
