// Figure 3: (a) p/(rho_s v_t^2) vs T/v_t^2 for phi = 0.105 ... 0.465, Fr_p = 65, <phi> = 0.1,
// slope-1 dashed line; (b) p/(rho_s T) vs phi for every non-cohesive run, eq. (3.5) dashed.
// Source: pressure.csv (p in the div u_s bin holding 0, section 3.1.1).
#include <algorithm>
#include <fmt/format.h>

#include "closures/kinetic_theory.hpp"
#include "figures/panels/figures.hpp"
#include "figures/panels/helpers.hpp"

namespace cgcm::figures {

namespace {

// (a), one phi bin (series k): its (T, p) bins, the eq. (3.4) line rho_s H T (series 100 + k)
// and the slope-1 check.
void pressure_vs_T_bin(Panel& p, FigureResult& res, const CsvTable& ta, const closures::Parameters& pr, double vt2,
                       double phi, std::size_t k) {
  const long g = phi_group_near(ta, phi);
  if (g < 0) {
    res.checks.push_back(not_enough("fig03a", fmt::format("slope1_phi{:g}", phi), "p scales with T (slope 1)",
                                    "", fmt::format("no pressure bins at phi = {:g}", phi)));
    return;
  }
  std::vector<double> x, y, se;
  double phibar = 0.0;
  for (std::size_t i : rows_where(ta, "i_phi", g)) {
    const double rho = at(ta, i, "rho_s");
    x.push_back(at(ta, i, "T") / vt2);
    y.push_back(at(ta, i, "p") / (rho * vt2));
    se.push_back(at(ta, i, "p_se") / (rho * vt2));
    phibar = at(ta, i, "phi");
    p.data.rows.push_back({static_cast<double>(k), phibar, x.back(), y.back(), se.back(), at(ta, i, "count"),
                           at(ta, i, "n_snapshots")});
  }
  p.series.push_back({false, "T_over_vt2", "p_over_rho_s_vt2", "p_over_rho_s_vt2_se", static_cast<double>(k),
                      fmt::format("phi = {:g}", phi), "points", static_cast<int>(k) + 1});
  const double H = closures::pressure_factor(phibar, pr);
  add_curve(*p.curves, 100.0 + static_cast<double>(k), grid(*std::min_element(x.begin(), x.end()),
                                                             *std::max_element(x.begin(), x.end()), 2, true),
            [&](double t) { return H * t; });
  p.series.push_back({true, "T_over_vt2", "p_over_rho_s_vt2", "", 100.0 + static_cast<double>(k),
                      fmt::format("eq. (3.4), phi = {:g}", phi), "dotted", static_cast<int>(k) + 1});
  res.checks.push_back(slope_check(
      "fig03a", fmt::format("slope1_phi{:g}", phi), fmt::format("p scales with T at phi = {:g} (slope 1)", phi),
      x, y, se, 1.0, 0.1,
      "allowance for the spread of T within a bin and the O(1/N_c) low bias of T at 3 d cells "
      "(figures/analysis/README.md)"));
}

// (a): p/(rho_s v_t^2) vs T/v_t^2 per phi bin, Fr_p = 65, <phi> = 0.1, with the slope-1 line.
void panel_03a(const Context& ctx, FigureResult& res, const std::vector<double>& phis) {
  const Selector sa = non_cohesive(65.0, 0.1);
  const auto ra = ctx.select(sa);
  const CsvTable* ta = ra.empty() ? nullptr : ctx.table(*ra.front(), 3, "pressure.csv");
  if (!ta) {
    res.skipped.push_back(skipped_msg("fig03a", sa));
    return;
  }
  const RunEntry& r = *ra.front();
  const double vt2 = r.c.v_t * r.c.v_t;
  Panel p = make_panel("fig03a", "Fig. 3(a): dimensionless pressure vs dimensionless granular temperature",
                       {{"phi", "1"}, {"T_over_vt2", "1"}, {"p_over_rho_s_vt2", "1"}, {"p_over_rho_s_vt2_se", "1"},
                        {"count", "1"}, {"n_snapshots", "1"}},
                       "T / v_t^2", "p / (rho_s v_t^2)", true, true);
  p.data.meta = source_meta(r, 3, "pressure.csv", *ta);
  p.curves = curve_table("Fig. 3(a) lines: slope 1 (dashed), p = rho_s H(phi) T eq. (3.4) per phi bin (dotted)",
                         {"T_over_vt2", "1"}, {"p_over_rho_s_vt2", "1"});
  const auto pr = r.params();
  for (std::size_t k = 0; k < phis.size(); ++k) pressure_vs_T_bin(p, res, *ta, pr, vt2, phis[k], k);
  if (!p.data.rows.empty()) {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (const auto& row : p.data.rows) lo = std::min(lo, row[2]), hi = std::max(hi, row[2]);
    add_slope_line(*p.curves, 99, lo, hi, lo, 1.0 * lo, 1.0);
    p.series.push_back({true, "T_over_vt2", "p_over_rho_s_vt2", "", 99, "slope 1", "dashed", 0});
  }
  res.panels.push_back(std::move(p));
}

// (b): p/(rho_s T) vs phi for every non-cohesive run, collapsing onto H(phi) of eq. (3.5).
void panel_03b(const Context& ctx, FigureResult& res) {
  const Selector sb = non_cohesive();
  const auto rb = ctx.select(sb);
  Panel p = make_panel("fig03b", "Fig. 3(b): pressure scaled by granular temperature vs local particle volume fraction",
                       {{"phi", "1"}, {"T_over_vt2", "1"}, {"p_over_rho_s_T", "1"}, {"p_over_rho_s_T_se", "1"},
                        {"H_eq3.5", "1"}, {"count", "1"}},
                       "phi", "p / (rho_s T)", false, true);
  std::vector<RatioGroup> groups;
  int k = 0;
  for (const RunEntry* r : rb) {
    const CsvTable* t = ctx.table(*r, 3, "pressure.csv");
    if (!t) continue;
    const auto pr = r->params();
    for (const auto& m : source_meta(*r, 3, "pressure.csv", *t)) p.data.meta.push_back(m);
    for (const auto& [g, rows] : group_rows(*t, "i_phi")) {
      RatioGroup rg{fmt::format("{} phi {:.3f}", r->name, at(*t, rows.front(), "phi")), {}, {}, 0.0, {}};
      for (std::size_t i : rows) {
        const double phi = at(*t, i, "phi"), H = closures::pressure_factor(phi, pr);
        const double y = at(*t, i, "p_over_rho_s_T"), s = at(*t, i, "p_over_rho_s_T_se");
        p.data.rows.push_back({static_cast<double>(k), phi, at(*t, i, "T") / (r->c.v_t * r->c.v_t), y, s, H,
                               at(*t, i, "count")});
        rg.r.push_back(y / H);
        rg.se.push_back(s / H);
        rg.count.push_back(count_at(*t, i));
        rg.phi += phi / static_cast<double>(rows.size());  // the bin's mean phi: the domain test
      }
      groups.push_back(std::move(rg));
    }
    p.series.push_back({false, "phi", "p_over_rho_s_T", "p_over_rho_s_T_se", static_cast<double>(k), run_label(*r),
                        "points", -1});
    ++k;
  }
  if (k == 0) {
    res.skipped.push_back(skipped_msg("fig03b", sb));
  } else {
    p.curves = curve_table("Fig. 3(b) dashed line: p/(rho_s T) = H(phi) = phi (1 + 4 eta phi g0), eq. (3.5)",
                           {"phi", "1"}, {"p_over_rho_s_T", "1"});
    const auto pr = rb.front()->params();
    add_curve(*p.curves, 0, grid(0.01, 0.6, 120, false), [&](double f) { return closures::pressure_factor(f, pr); });
    p.series.push_back({true, "phi", "p_over_rho_s_T", "", 0, "eq. (3.5)", "dashed", 0});
    Domain dom;
    dom.exclude_slugs(ctx, rb);
    res.checks.push_back(collapse_check(
        "fig03b", "H_eq3.5", "p/(rho_s T) of all runs collapses onto H(phi), eq. (3.5)", groups, 0.15,
        "e_eff of eq. (3.16) instead of e_p in eta lowers H by 5-7 % for frictional spheres, as in the cooling-gas "
        "check of figures/analysis",
        3, dom));
    res.panels.push_back(std::move(p));
  }
}

}  // namespace

FigureResult figure_03(const Context& ctx) {
  FigureResult res;
  const std::vector<double> phis{0.105, 0.195, 0.315, 0.405, 0.465};
  panel_03a(ctx, res, phis);
  panel_03b(ctx, res);
  return res;
}

}  // namespace cgcm::figures
