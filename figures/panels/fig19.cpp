// Figure 19 (appendix B): drag-law independence, <phi> = 0.1, Wen & Yu (d = 75 um) vs Beetstra
// (d = 145 um). (a) p/(rho_s T) vs phi (pressure.csv), eq. (3.5) dashed; (b) mu_s/(rho_s d v_t)
// vs T/v_t^2 (shear_viscosity.csv) at phi = 0.105, 0.195, 0.315.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "closures/non_cohesive.hpp"
#include "figures/panels/figures.hpp"
#include "figures/panels/helpers.hpp"

namespace cgcm::figures {

namespace {

// One run's phi bin: its count-weighted mean over the T bins (the mean over its cells, as
// collapse_check takes a group's) and the cells behind it.
struct BinMean {
  Mean m;
  double count = 0.0;
};
BinMean bin_mean(const std::vector<double>& v, const std::vector<double>& se, const std::vector<double>& n) {
  BinMean b;
  b.m = count_weighted_mean(v, se, n);
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (std::isfinite(v[i]) && std::isfinite(se[i]) && std::isfinite(n[i])) b.count += n[i];
  }
  if (b.m.n == 0) b.m = weighted_mean(v, se), b.count = nan;  // no cell counts in the table: 1/se^2 over T
  return b;
}

// Per phi bin present in both runs, the ratio (Wen & Yu / Beetstra) of their count-weighted
// means over T, at the Wen & Yu bin's mean phi (the domain test). A group holds one ratio, so
// its weight does not change its mean or se; it is the smaller of the two runs' cell counts
// (the ratio is as well sampled as its sparser run).
std::vector<RatioGroup> drag_ratios(const std::map<long, BinMean> (&m)[2], const std::map<long, double>& phi_of) {
  std::vector<RatioGroup> out;
  for (const auto& [g, b0] : m[0]) {
    if (!m[1].count(g)) continue;
    const Mean &m0 = b0.m, &m1 = m[1].at(g).m;
    out.push_back({fmt::format("phi bin {}", g), {m0.value / m1.value}, {ratio_se(m0.value, m0.se, m1.value, m1.se)},
                   phi_of.at(g), {std::min(b0.count, m[1].at(g).count)}});
  }
  return out;
}

// (a): p/(rho_s T) vs phi of both runs, eq. (3.5) dashed; their ratio per phi bin.
void panel_19a(const Context& ctx, FigureResult& res, const RunEntry* const (&runs)[2], const char* const (&lab)[2]) {
  Panel a = make_panel("fig19a", "Fig. 19(a): pressure scaled by granular temperature vs phi, Wen & Yu and Beetstra drag",
                       {{"phi", "1"}, {"p_over_rho_s_T", "1"}, {"p_over_rho_s_T_se", "1"}}, "phi", "p / (rho_s T)", false,
                       true);
  std::map<long, BinMean> pm[2];
  std::map<long, double> phi_a;  // i_phi -> the bin's mean phi (Wen & Yu run): the domain test
  for (int k = 0; k < 2; ++k) {
    const CsvTable* t = ctx.table(*runs[k], 3, "pressure.csv");
    if (!t) continue;
    const auto pr = runs[k]->params();
    for (const auto& m : source_meta(*runs[k], 3, "pressure.csv", *t)) a.data.meta.push_back(m);
    for (const auto& [g, rows] : group_rows(*t, "i_phi")) {
      std::vector<double> v, se, n;
      for (std::size_t i : rows) {
        n.push_back(count_at(*t, i));
        a.data.rows.push_back({static_cast<double>(k), at(*t, i, "phi"), at(*t, i, "p_over_rho_s_T"),
                               at(*t, i, "p_over_rho_s_T_se")});
        const double H = closures::pressure_factor(at(*t, i, "phi"), pr);
        v.push_back(at(*t, i, "p_over_rho_s_T") / H), se.push_back(at(*t, i, "p_over_rho_s_T_se") / H);
        if (k == 0) phi_a[g] += at(*t, i, "phi") / static_cast<double>(rows.size());
      }
      pm[k][g] = bin_mean(v, se, n);
    }
    a.series.push_back({false, "phi", "p_over_rho_s_T", "p_over_rho_s_T_se", static_cast<double>(k),
                        std::string(lab[k]) + ", d = " + fmt::format("{:.0f} um", runs[k]->c.d * 1e6), "points", k + 1});
  }
  a.curves = curve_table("Fig. 19(a) dashed: eq. (3.5)", {"phi", "1"}, {"p_over_rho_s_T", "1"});
  const auto pr0 = runs[0]->params();
  add_curve(*a.curves, 0, grid(0.01, 0.6, 120, false), [&](double f) { return closures::pressure_factor(f, pr0); });
  a.series.push_back({true, "phi", "p_over_rho_s_T", "", 0, "eq. (3.5)", "dashed", 0});
  res.checks.push_back(collapse_check("fig19a", "pressure_drag_independent",
                                      "p/(rho_s T) is the same for the two drag laws (ratio W-Y/B per phi bin)",
                                      drag_ratios(pm, phi_a), 0.1,
                                      "10 %: drag changes mesostructure and T, not the equation of state", 3));
  res.panels.push_back(std::move(a));
}

// (b): mu_s/(rho_s d v_t) vs T/v_t^2 at phi = 0.105, 0.195, 0.315 of both runs; per phi bin the
// ratio of the runs' mu_s/mu_s(Table 2).
void panel_19b(const Context& ctx, FigureResult& res, const RunEntry* const (&runs)[2], const char* const (&lab)[2]) {
  Panel b = make_panel("fig19b", "Fig. 19(b): shear viscosity vs granular temperature, Wen & Yu and Beetstra drag",
                       {{"phi", "1"}, {"T_over_vt2", "1"}, {"mu_s_over_rho_s_d_vt", "1"}, {"mu_s_over_rho_s_d_vt_se", "1"}},
                       "T / v_t^2", "mu_s / (rho_s d v_t)", true, true);
  const std::vector<double> phis{0.105, 0.195, 0.315};
  std::map<long, BinMean> mm[2];
  std::map<long, double> phi_b;
  for (int k = 0; k < 2; ++k) {
    const CsvTable* t = ctx.table(*runs[k], 3, "shear_viscosity.csv");
    if (!t) continue;
    const auto pr = runs[k]->params();
    const double vt = runs[k]->c.v_t, d = runs[k]->c.d;
    for (const auto& m : source_meta(*runs[k], 3, "shear_viscosity.csv", *t)) b.data.meta.push_back(m);
    for (const auto& [g, rows] : group_rows(*t, "i_phi")) {
      std::vector<double> v, se, n;
      for (std::size_t i : rows) {
        n.push_back(count_at(*t, i));
        const double model = closures::shear_viscosity(at(*t, i, "phi"), at(*t, i, "T"), pr);
        v.push_back(at(*t, i, "mu_s") / model), se.push_back(at(*t, i, "mu_s_se") / model);
        if (k == 0) phi_b[g] += at(*t, i, "phi") / static_cast<double>(rows.size());
      }
      mm[k][g] = bin_mean(v, se, n);
    }
    for (std::size_t j = 0; j < phis.size(); ++j) {
      const long g = phi_group_near(*t, phis[j]);
      if (g < 0) continue;
      for (std::size_t i : rows_where(*t, "i_phi", g)) {
        const double sc = at(*t, i, "rho_s") * d * vt;
        b.data.rows.push_back({10.0 * k + static_cast<double>(j), at(*t, i, "phi"), at(*t, i, "T") / (vt * vt),
                               at(*t, i, "mu_s") / sc, at(*t, i, "mu_s_se") / sc});
      }
      b.series.push_back({false, "T_over_vt2", "mu_s_over_rho_s_d_vt", "mu_s_over_rho_s_d_vt_se",
                          10.0 * k + static_cast<double>(j), fmt::format("{}, phi = {:g}", lab[k], phis[j]),
                          k == 0 ? "points" : "open", static_cast<int>(j) + 1});
    }
  }
  res.checks.push_back(collapse_check("fig19b", "mu_s_drag_independent",
                                      "mu_s vs T is the same for the two drag laws: per phi bin, the ratio of the runs' "
                                      "mu_s/mu_s(Table 2) (count-weighted over T)",
                                      drag_ratios(mm, phi_b), 0.2,
                                      "20 %: the runs cover different T ranges, compared through Table 2", 3));
  res.panels.push_back(std::move(b));
}

}  // namespace

FigureResult figure_19(const Context& ctx) {
  FigureResult res;
  Selector sb;
  sb.phi_mean = 0.1, sb.Bo = 0.0, sb.drag = "beetstra";
  Selector sw = non_cohesive(65.0, 0.1);
  auto rb = ctx.select(sb), rw = ctx.select(sw);
  if (rw.empty()) rw = ctx.select(non_cohesive(std::nullopt, 0.1));
  if (rb.empty() || rw.empty()) {
    res.skipped.push_back(skipped_msg("fig19", rb.empty() ? sb : sw));
    return res;
  }
  const RunEntry* runs[2] = {rw.front(), rb.front()};
  const char* lab[2] = {"W-Y", "B"};
  panel_19a(ctx, res, runs, lab);
  panel_19b(ctx, res, runs, lab);
  return res;
}

}  // namespace cgcm::figures
