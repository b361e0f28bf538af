// Figure 12: p/(rho_s v_t^2) vs T/v_t^2 for phi bins, cohesive runs Fr_p = 65, <phi> = 0.3,
// (a) Bo* = 960, (b) Bo* = 96; eq. (3.28) per phi bin dotted. Source: pressure.csv.
// Bins with p <= 0 (net attraction at low T and phi < ~0.37) are in the CSV; the log axis
// of the plot leaves them out, as the paper's does.
#include <algorithm>
#include <fmt/format.h>

#include "closures/cohesive.hpp"
#include "figures/panels/figures.hpp"
#include "figures/panels/helpers.hpp"

namespace cgcm::figures {

namespace {
void panel(const Context& ctx, double bo, const std::string& id, FigureResult& res) {
  const Selector s = cohesive(bo);
  const auto [src, t] = ctx.first_table(s, "pressure.csv");
  if (!t) {
    res.skipped.push_back(skipped_msg(id, s));
    return;
  }
  const RunEntry& r = *src;
  const auto pr = r.params();
  const double vt2 = r.c.v_t * r.c.v_t;
  // The checks need a fluidized run (a static clump has no T dependence to test).
  Domain dom_high = cohesive_domain("T > 10 T_c(phi)"), dom_low = cohesive_domain("T < T_c(phi)/10");
  dom_high.admit(ctx, r), dom_low.admit(ctx, r);
  Panel p = make_panel(id, fmt::format("Fig. 12({}): dimensionless pressure vs dimensionless T, Bo* = {:g}",
                                       bo > 500 ? "a" : "b", bo),
                       {{"phi", "1"}, {"T_over_vt2", "1"}, {"p_over_rho_s_vt2", "1"}, {"p_over_rho_s_vt2_se", "1"},
                        {"model_eq3.28", "1"}},
                       "T / v_t^2", "p / (rho_s v_t^2)", true, true);
  p.data.meta = source_meta(r, 3, "pressure.csv", *t);
  p.curves = curve_table("eq. (3.28) per phi bin", {"T_over_vt2", "1"}, {"p_over_rho_s_vt2", "1"});
  const std::vector<double> phis{0.105, 0.195, 0.315, 0.405, 0.465};
  std::vector<RatioGroup> high;
  std::vector<double> slopes, slopes_se;
  for (std::size_t k = 0; k < phis.size(); ++k) {
    const long g = phi_group_near(*t, phis[k]);
    if (g < 0) continue;
    std::vector<double> xs, lx, ly, ls;
    double phibar = phis[k];
    RatioGroup rg{fmt::format("phi {:g}", phis[k]), {}, {}, phis[k], {}};
    for (std::size_t i : rows_where(*t, "i_phi", g)) {
      const double phi = at(*t, i, "phi"), T = at(*t, i, "T"), rho = at(*t, i, "rho_s");
      const double v = at(*t, i, "p"), se = at(*t, i, "p_se");
      phibar = phi;
      p.data.rows.push_back({static_cast<double>(k), phi, T / vt2, v / (rho * vt2), se / (rho * vt2),
                             closures::cohesive_pressure(phi, T, pr) / (pr.rho_s * vt2)});
      xs.push_back(T / vt2);
      const double Tc = cohesive_T(phi, pr);
      const double kin = pr.rho_s * closures::pressure_factor(phi, pr) * T;
      if (T > 10 * Tc) rg.r.push_back(v / kin), rg.se.push_back(se / kin), rg.count.push_back(count_at(*t, i));
      const double dp = std::abs(closures::cohesive_pressure(phi, 0.0, pr));
      if (T < Tc / 10 && dp > 0) lx.push_back(std::log10(T)), ly.push_back(v / dp), ls.push_back(se / dp);
    }
    if (!rg.r.empty()) high.push_back(rg);
    if (lx.size() >= 3) {
      const SlopeFit f = lin_slope(lx, ly, ls);
      if (f.ok && std::isfinite(f.se)) slopes.push_back(f.slope), slopes_se.push_back(f.se);
    }
    p.series.push_back({false, "T_over_vt2", "p_over_rho_s_vt2", "p_over_rho_s_vt2_se", static_cast<double>(k),
                        fmt::format("phi = {:g}", phis[k]), "points", static_cast<int>(k) + 1});
    add_curve(*p.curves, static_cast<double>(k),
              grid(*std::min_element(xs.begin(), xs.end()), *std::max_element(xs.begin(), xs.end()), 40, true),
              [&](double x) { return closures::cohesive_pressure(phibar, x * vt2, pr) / (pr.rho_s * vt2); });
    p.series.push_back({true, "T_over_vt2", "p_over_rho_s_vt2", "", static_cast<double>(k),
                        fmt::format("eq. (3.28), phi = {:g}", phis[k]), "dotted", static_cast<int>(k) + 1});
  }
  res.checks.push_back(collapse_check(id, "high_T_kinetic",
                                      "at high T cohesion has little effect: p = rho_s H(phi) T (Bagnold/inertial regime)",
                                      high, 0.15, "as fig03b; bins with T > 10 T_c(phi), T_c where rho_s H T equals the "
                                                  "cohesive correction of eq. (3.28)",
                                      2, dom_high));
  const Mean m = weighted_mean(slopes, slopes_se);
  const std::string claim = "at low T the pressure is rate (T) independent (cohesive regime)";
  const std::string tol = "weighted mean over phi bins of d(p/|p_coh(T=0)|)/d log10 T within 0.1 + 3 se of 0 (a change "
                          "under 10 % of the cohesive pressure per decade), bins with T < T_c/10";
  if (m.n < 2 || !std::isfinite(m.se)) {
    res.checks.push_back(not_enough(id, "low_T_rate_independent", claim, tol,
                                    fmt::format("{} phi bins with >= 3 low-T bins (needs 2)", m.n), dom_low));
  } else {
    Check c{id, "low_T_rate_independent", claim, tol};
    c.statistic = m.value;
    c.threshold = 0.1 + 3 * m.se;
    c.status = std::abs(m.value) <= c.threshold ? Status::pass : Status::fail;
    c.detail = fmt::format("slope {:.4f} +- {:.4f} per decade over {} phi bins", m.value, m.se, m.n);
    res.checks.push_back(with_domain(c, dom_low));
  }
  res.panels.push_back(std::move(p));
}
}  // namespace

FigureResult figure_12(const Context& ctx) {
  FigureResult res;
  panel(ctx, 960.0, "fig12a", res);
  panel(ctx, 96.0, "fig12b", res);
  return res;
}

}  // namespace cgcm::figures
