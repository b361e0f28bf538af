// Figure 17: -sigma:grad u_s d/(rho_s v_t^3) vs T/v_t^2 for phi bins, cohesive Bo* = 960,
// Fr_p = 65, <phi> = 0.3, conditioned on div u_s = 0 (the div bin holding 0 of
// bins_phi_T_div.csv). Lines: the cohesive PTE balance of Table 2 (default; errata #5) with
// the bin's gammadot (solid), and the non-cohesive min(J_g, J_c) (dotted).
#include <fmt/format.h>

#include "closures/cohesive.hpp"
#include "figures/panels/figures.hpp"
#include "figures/panels/helpers.hpp"

namespace cgcm::figures {

FigureResult figure_17(const Context& ctx) {
  FigureResult res;
  const Selector s = cohesive(960.0);
  const auto [src, t] = ctx.first_table(s, "bins_phi_T_div.csv");
  if (!t) {
    res.skipped.push_back(skipped_msg("fig17", s));
    return res;
  }
  const RunEntry& r = *src;
  auto pr = r.params();
  auto pr334 = pr;
  pr334.cohesive_pte_form = closures::CohesivePteForm::eq334;
  const double vt = r.c.v_t, d = r.c.d, sc = pr.rho_s * vt * vt * vt / d;
  // A fluidized run only (helpers.hpp fluidization): a static clump has no PTE balance to test.
  Domain dom = cohesive_domain("the div u_s bin holding 0"),
         dom_high = cohesive_domain("the div u_s bin holding 0, where the models differ by < 5 %");
  dom.admit(ctx, r), dom_high.admit(ctx, r);
  Panel p = make_panel("fig17", "Fig. 17: dimensionless PTE production vs dimensionless T at div u_s = 0, Bo* = 960",
                       {{"phi", "1"}, {"T_over_vt2", "1"}, {"production_scaled", "1"}, {"production_scaled_se", "1"},
                        {"model_table2", "1"}, {"model_eq3.34", "1"}, {"model_non_cohesive", "1"}},
                       "T / v_t^2", "-sigma:grad(u_s) d / (rho_s v_t^3)", true, true);
  p.data.meta = source_meta(r, 3, "bins_phi_T_div.csv", *t);
  p.data.meta.push_back("rows: the div u_s bin holding 0 (div_lo <= 0 < div_hi); models with the bin's gammadot and div");
  const std::vector<double> phis{0.195, 0.315, 0.465};
  std::vector<RatioGroup> all, high;
  for (std::size_t k = 0; k < phis.size(); ++k) {
    const long g = phi_group_near(*t, phis[k]);
    if (g < 0) continue;
    RatioGroup ra{fmt::format("phi {:g}", phis[k]), {}, {}, phis[k], {}}, rh = ra;
    for (std::size_t i : rows_where(*t, "i_phi", g)) {
      if (!(at(*t, i, "div_u_s_lo") <= 0.0 && at(*t, i, "div_u_s_hi") > 0.0)) continue;
      const double phi = at(*t, i, "phi"), T = at(*t, i, "T"), div = at(*t, i, "div_u_s"), gd = at(*t, i, "gamma_dot");
      const double v = at(*t, i, "production"), se = at(*t, i, "production_se");
      const double m2 = closures::cohesive_dissipation(phi, T, div, gd, pr);
      const double m334 = closures::cohesive_dissipation(phi, T, div, gd, pr334);
      const double mnc = closures::dissipation(phi, T, div, pr);
      p.data.rows.push_back({static_cast<double>(k), phi, T / (vt * vt), v / sc, se / sc, m2 / sc, m334 / sc, mnc / sc});
      const double n = count_at(*t, i);  // the cells of the div bin holding 0
      ra.r.push_back(v / m2), ra.se.push_back(se / m2), ra.count.push_back(n);
      if (std::abs(m2 / mnc - 1) < 0.05) rh.r.push_back(v / mnc), rh.se.push_back(se / mnc), rh.count.push_back(n);
    }
    all.push_back(ra);
    if (!rh.r.empty()) high.push_back(rh);
    p.series.push_back({false, "T_over_vt2", "production_scaled", "production_scaled_se", static_cast<double>(k),
                        fmt::format("phi = {:g}", phis[k]), "points", static_cast<int>(k) + 1});
    p.series.push_back({false, "T_over_vt2", "model_table2", "", static_cast<double>(k),
                        fmt::format("Table 2 (3.34 family), phi = {:g}", phis[k]), "lines", static_cast<int>(k) + 1});
    p.series.push_back({false, "T_over_vt2", "model_non_cohesive", "", static_cast<double>(k),
                        fmt::format("non-cohesive (3.23), phi = {:g}", phis[k]), "dotted", static_cast<int>(k) + 1});
  }
  res.checks.push_back(collapse_check("fig17", "cohesive_pte_table2",
                                      "the cohesive PTE balance (Table 2 form; eqs. 3.24, 3.21, 3.34) captures all regimes",
                                      all, 0.3, "e_coh (alpha_e) and alpha_coh3 are one-figure fits; the balance is local", 2,
                                      dom));
  res.checks.push_back(collapse_check("fig17", "high_T_non_cohesive", "at high T cohesion has little effect on the production",
                                      high, 0.3, "bins where the cohesive and non-cohesive models differ by < 5 %", 2,
                                      dom_high));
  res.panels.push_back(std::move(p));
  return res;
}

}  // namespace cgcm::figures
