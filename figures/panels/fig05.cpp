// Figure 5: (a) mu_b/(rho_s d v_t) vs T/v_t^2 at phi = 0.315, 0.435 (Fr_p = 799, <phi> = 0.1),
// compaction filled, dilation open, slope-1/2 dashed line; (b) mu_b/(rho_s d sqrt T) vs phi for
// every non-cohesive run, eq. (3.8) with alpha_mub = 1.5 (solid) and 1 (dashed).
// Source: bulk_viscosity.csv (slopes of tr sigma vs -div u_s, section 3.1.2).
#include <algorithm>
#include <fmt/format.h>

#include "closures/non_cohesive.hpp"
#include "figures/panels/figures.hpp"
#include "figures/panels/helpers.hpp"

namespace cgcm::figures {

namespace {

const char* const branches[] = {"compaction", "dilation"};

// (a), one phi bin and branch b (series 2 k + b): mu_b/(rho_s d v_t) against T/v_t^2 and the
// slope-1/2 check; lo, hi, y0 follow the points for the slope line.
void bulk_vs_T_branch(Panel& p, FigureResult& res, const CsvTable& t, long g, double phi, std::size_t k, int b,
                      double vt, double d, double& lo, double& hi, double& y0) {
  const std::string br = branches[b];
  std::vector<double> x, y, se;
  if (g >= 0) {
    for (std::size_t i : rows_where(t, "i_phi", g)) {
      const double rho = at(t, i, "rho_s"), v = at(t, i, br + "_slope");
      if (!std::isfinite(v) || at(t, i, br + "_n") < 2) continue;
      x.push_back(at(t, i, "T") / (vt * vt));
      y.push_back(v / (rho * d * vt));
      se.push_back(at(t, i, br + "_slope_se") / (rho * d * vt));
      p.data.rows.push_back({2.0 * static_cast<double>(k) + b, at(t, i, "phi"), static_cast<double>(b),
                             x.back(), y.back(), se.back()});
      lo = std::min(lo, x.back()), hi = std::max(hi, x.back());
      if (std::isnan(y0) && y.back() > 0) y0 = y.back() / std::sqrt(x.back());
    }
  }
  p.series.push_back({false, "T_over_vt2", "mu_b_over_rho_s_d_vt", "mu_b_over_rho_s_d_vt_se",
                      2.0 * static_cast<double>(k) + b, fmt::format("phi = {:g}, {}", phi, br),
                      b == 0 ? "points" : "open", static_cast<int>(k) + 1});
  res.checks.push_back(slope_check("fig05a", fmt::format("slope_half_phi{:g}_{}", phi, br),
                                   fmt::format("mu_b scales with sqrt(T) ({}, phi = {:g})", br, phi), x, y,
                                   se, 0.5, 0.1,
                                   "allowance for the dependence of mu_b on div u_s/(sqrt(T)/d) the paper notes "
                                   "(section 3.1.2) and the spread of T within a bin"));
}

// (a): mu_b/(rho_s d v_t) vs T/v_t^2 at phi = 0.315, 0.435, both branches, slope-1/2 line.
void panel_05a(const Context& ctx, FigureResult& res) {
  const Selector s = non_cohesive(799.0, 0.1);
  const auto runs = ctx.select(s);
  const CsvTable* t = runs.empty() ? nullptr : ctx.table(*runs.front(), 3, "bulk_viscosity.csv");
  if (!t) {
    res.skipped.push_back(skipped_msg("fig05a", s));
    return;
  }
  const RunEntry& r = *runs.front();
  const double vt = r.c.v_t, d = r.c.d;
  Panel p = make_panel("fig05a", "Fig. 5(a): dimensionless bulk viscosity vs dimensionless granular temperature",
                       {{"phi", "1"}, {"branch", "1"}, {"T_over_vt2", "1"}, {"mu_b_over_rho_s_d_vt", "1"},
                        {"mu_b_over_rho_s_d_vt_se", "1"}},
                       "T / v_t^2", "mu_b / (rho_s d v_t)", true, true);
  p.data.meta = source_meta(r, 3, "bulk_viscosity.csv", *t);
  p.data.meta.push_back("branch 0 = compaction (div u_s < 0, filled), 1 = dilation (div u_s > 0, open)");
  p.curves = curve_table("Fig. 5(a) dashed line: slope 1/2", {"T_over_vt2", "1"}, {"mu_b_over_rho_s_d_vt", "1"});
  double lo = HUGE_VAL, hi = -HUGE_VAL, y0 = nan;
  const std::vector<double> phis{0.315, 0.435};
  for (std::size_t k = 0; k < phis.size(); ++k) {
    const long g = phi_group_near(*t, phis[k]);
    for (int b = 0; b < 2; ++b) bulk_vs_T_branch(p, res, *t, g, phis[k], k, b, vt, d, lo, hi, y0);
  }
  if (std::isfinite(y0)) {
    add_slope_line(*p.curves, 99, lo, hi, lo, y0 * std::sqrt(lo), 0.5);
    p.series.push_back({true, "T_over_vt2", "mu_b_over_rho_s_d_vt", "", 99, "slope 1/2", "dashed", 0});
  }
  res.panels.push_back(std::move(p));
}

// What (b) gathers over the runs: the ratio to eq. (3.8) per (run, phi bin) and branch, and the
// compaction - dilation differences at the same (phi, T).
struct BulkScaled {
  std::vector<RatioGroup> groups[2];
  std::vector<double> diff, diff_se;
};

// (b), one run (series 2 k + b): mu_b/(rho_s d sqrt T) per bin and branch against eq. (3.8).
// The collapse weights: the cell samples behind each branch's fit, from bins_phi_T_div.csv
// (div_t; bulk_viscosity.csv has no count). Without div_t the groups have no counts.
void bulk_vs_phi_run(Panel& p, BulkScaled& out, const RunEntry* r, const CsvTable* t, const CsvTable* div_t,
                     const closures::Parameters& pr, int k) {
  for (const auto& m : source_meta(*r, 3, "bulk_viscosity.csv", *t)) p.data.meta.push_back(m);
  std::map<std::pair<long, long>, DivCounts> dc;
  if (div_t) dc = div_counts(*div_t);
  for (const auto& [g, rows] : group_rows(*t, "i_phi")) {
    RatioGroup rg[2];
    rg[0].phi = rg[1].phi = 0.0;
    for (std::size_t i : rows) {
      const double phi = at(*t, i, "phi"), T = at(*t, i, "T"), rho = at(*t, i, "rho_s");
      rg[0].phi += phi / static_cast<double>(rows.size()), rg[1].phi = rg[0].phi;
      const double sc = rho * r->c.d * std::sqrt(T);
      double v[2], sv[2];
      for (int b = 0; b < 2; ++b) {
        const std::string br = branches[b];
        v[b] = at(*t, i, br + "_n") >= 2 ? at(*t, i, br + "_slope") / sc : nan;
        sv[b] = at(*t, i, br + "_slope_se") / sc;
        const double model = closures::bulk_viscosity(phi, T, b == 0 ? -1.0 : 1.0, pr) / (pr.rho_s * pr.d * std::sqrt(T));
        if (!std::isfinite(v[b])) continue;
        p.data.rows.push_back({2.0 * k + b, phi, static_cast<double>(b), T / (r->c.v_t * r->c.v_t), v[b], sv[b], model});
        rg[b].label = fmt::format("{} phi {:.3f} {}", r->name, phi, br);
        rg[b].r.push_back(v[b] / model);
        rg[b].se.push_back(sv[b] / model);
        const auto it = dc.find({g, std::lround(at(*t, i, "i_T"))});
        rg[b].count.push_back(it == dc.end() ? nan : b == 0 ? it->second.compaction : it->second.dilation);
      }
      if (std::isfinite(v[0]) && std::isfinite(v[1]) && Domain{}.contains_phi(phi)) {
        out.diff.push_back(v[0] - v[1]);
        out.diff_se.push_back(std::hypot(sv[0], sv[1]));
      }
    }
    for (int b = 0; b < 2; ++b) {
      if (!rg[b].r.empty()) out.groups[b].push_back(rg[b]);
    }
  }
  for (int b = 0; b < 2; ++b) {
    p.series.push_back({false, "phi", "mu_b_over_rho_s_d_sqrtT", "mu_b_over_rho_s_d_sqrtT_se", 2.0 * k + b,
                        run_label(*r) + ", " + branches[b], b == 0 ? "points" : "open", k + 1});
  }
}

// (b): mu_b/(rho_s d sqrt T) vs phi for every non-cohesive run, against eq. (3.8) with
// alpha_mub = 1.5 (compaction) and 1 (dilation).
void panel_05b(const Context& ctx, FigureResult& res) {
  const Selector s = non_cohesive();
  Panel p = make_panel("fig05b", "Fig. 5(b): bulk viscosity scaled by granular temperature vs local particle volume fraction",
                       {{"phi", "1"}, {"branch", "1"}, {"T_over_vt2", "1"}, {"mu_b_over_rho_s_d_sqrtT", "1"},
                        {"mu_b_over_rho_s_d_sqrtT_se", "1"}, {"model_eq3.8", "1"}},
                       "phi", "mu_b / (rho_s d sqrt(T))", false, true);
  p.data.meta.push_back("branch 0 = compaction (div u_s < 0, filled; model alpha_mub = 1.5), 1 = dilation (open; 1)");
  BulkScaled sc;
  int k = 0;
  closures::Parameters pr0;
  for (const RunEntry* r : ctx.select(s)) {
    const CsvTable* t = ctx.table(*r, 3, "bulk_viscosity.csv");
    if (!t) continue;
    const auto pr = r->params();
    pr0 = pr;
    bulk_vs_phi_run(p, sc, r, t, ctx.table(*r, 3, "bins_phi_T_div.csv"), pr, k);
    ++k;
  }
  if (k == 0) {
    res.skipped.push_back(skipped_msg("fig05b", s));
    return;
  }
  p.curves = curve_table("Fig. 5(b): eq. (3.8), alpha_mub = 1.5 (series 100, solid) and 1 (series 101, dashed)",
                         {"phi", "1"}, {"mu_b_over_rho_s_d_sqrtT", "1"});
  for (int b = 0; b < 2; ++b) {
    add_curve(*p.curves, 100 + b, grid(0.01, 0.6, 120, false), [&](double f) {
      return closures::bulk_viscosity(f, 1.0, b == 0 ? -1.0 : 1.0, pr0) / (pr0.rho_s * pr0.d);
    });
    p.series.push_back({true, "phi", "mu_b_over_rho_s_d_sqrtT", "", 100.0 + b,
                        b == 0 ? "eq. (3.8), alpha = 1.5" : "eq. (3.8), alpha = 1", b == 0 ? "lines" : "dashed", 0});
  }
  res.checks.push_back(sign_check("fig05b", "compaction_above_dilation",
                                  "mu_b is larger for compaction than for dilation at the same phi and T",
                                  weighted_mean(sc.diff, sc.diff_se), +1,
                                  "weighted mean over every (run, phi, T) of the scaled compaction - dilation difference"));
  const std::string why = "alpha_mub is fitted to one or two significant figures and mu_b depends weakly on "
                          "div u_s/(sqrt(T)/d) (section 3.1.2)";
  res.checks.push_back(collapse_check("fig05b", "compaction_eq3.8", "compaction mu_b collapses onto eq. (3.8), alpha_mub = 1.5",
                                      sc.groups[0], 0.25, why));
  res.checks.push_back(collapse_check("fig05b", "dilation_eq3.8", "dilation mu_b collapses onto eq. (3.8), alpha_mub = 1",
                                      sc.groups[1], 0.25, why));
  res.panels.push_back(std::move(p));
}

}  // namespace

FigureResult figure_05(const Context& ctx) {
  FigureResult res;
  panel_05a(ctx, res);
  panel_05b(ctx, res);
  return res;
}

}  // namespace cgcm::figures
