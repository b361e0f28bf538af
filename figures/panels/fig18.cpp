// Figure 18 (appendix A): sigma_ii / ((1/3) tr sigma) vs phi, non-cohesive Fr_p = 65 runs of
// every <phi>. Source: bins_phi_T.csv (sigma_xx, sigma_yy, sigma_zz, p per (phi, T) bin),
// combined over T per phi bin (weighted mean of the per-bin ratios).
#include <fmt/format.h>

#include "figures/panels/figures.hpp"
#include "figures/panels/helpers.hpp"

namespace cgcm::figures {

FigureResult figure_18(const Context& ctx) {
  FigureResult res;
  const Selector s = non_cohesive(65.0);
  Panel p = make_panel("fig18", "Fig. 18: normal stress components scaled by the trace of the stress vs phi",
                       {{"component", "1"}, {"phi", "1"}, {"sigma_ii_over_third_trace", "1"},
                        {"sigma_ii_over_third_trace_se", "1"}, {"T_bins", "1"}},
                       "phi", "sigma_ii / ((1/3) tr sigma)", false, false);
  p.data.meta.push_back("component 0 = xx, 1 = yy (horizontal), 2 = zz (vertical); weighted mean over the T bins of a "
                        "phi bin of the per-bin ratio (se by first-order propagation)");
  const char* comp[] = {"sigma_xx", "sigma_yy", "sigma_zz"};
  std::vector<RatioGroup> xy, high;
  std::vector<double> zphi, zval, zse;
  // The paper's phi range and suspensions only: the zz slope is fitted to the phi bins of
  // the runs inside them.
  Domain dom;
  dom.exclude_slugs(ctx, ctx.select(s));
  Domain high_dom = dom;
  high_dom.rows = "phi >= 0.3, each component's ratio over the T bins of a (run, phi bin)";
  int k = 0;
  for (const RunEntry* r : ctx.select(s)) {
    const bool slug = dom.slug_run(r->name);
    const CsvTable* t = ctx.table(*r, 3, "bins_phi_T.csv");
    if (!t) continue;
    for (const auto& m : source_meta(*r, 3, "bins_phi_T.csv", *t)) p.data.meta.push_back(m);
    for (const auto& [g, rows] : group_rows(*t, "i_phi")) {
      std::vector<double> v[3], se[3], rxy, sxy, cnt;
      double phi = 0.0;
      for (std::size_t i : rows) {
        phi = at(*t, i, "phi");
        cnt.push_back(count_at(*t, i));
        const double tr = at(*t, i, "p"), str = at(*t, i, "p_se");
        for (int c = 0; c < 3; ++c) {
          const std::string n = comp[c];
          v[c].push_back(at(*t, i, n) / tr);
          se[c].push_back(ratio_se(at(*t, i, n), at(*t, i, n + "_se"), tr, str));
        }
        rxy.push_back(at(*t, i, "sigma_xx") / at(*t, i, "sigma_yy"));
        sxy.push_back(ratio_se(at(*t, i, "sigma_xx"), at(*t, i, "sigma_xx_se"), at(*t, i, "sigma_yy"),
                               at(*t, i, "sigma_yy_se")));
      }
      xy.push_back({fmt::format("{} phi {:.3f}", r->name, phi), rxy, sxy, phi, cnt});
      for (int c = 0; c < 3; ++c) {
        const Mean m = weighted_mean(v[c], se[c]);
        p.data.rows.push_back({3.0 * k + c, static_cast<double>(c), phi, m.value, m.se, static_cast<double>(m.n)});
        // The check's group: the component's T bins with their cell counts (collapse_check
        // takes their count-weighted mean); the panel row above stays the 1/se^2 mean.
        if (phi >= 0.3) high.push_back({fmt::format("{} phi {:.3f} {}", r->name, phi, comp[c]), v[c], se[c], phi, cnt});
        if (c == 2 && !slug && dom.contains_phi(phi)) zphi.push_back(phi), zval.push_back(m.value), zse.push_back(m.se);
      }
    }
    for (int c = 0; c < 3; ++c) {
      p.series.push_back({false, "phi", "sigma_ii_over_third_trace", "sigma_ii_over_third_trace_se", 3.0 * k + c,
                          run_label(*r) + ", " + comp[c], c == 2 ? "points" : "open", c + 1});
    }
    ++k;
  }
  if (k == 0) {
    res.skipped.push_back(skipped_msg("fig18", s));
    return res;
  }
  res.checks.push_back(collapse_check("fig18", "xx_equals_yy", "sigma_xx and sigma_yy are indistinguishable", xy, 0.05,
                                      "'to within computational accuracy' read as 5 %", 3, dom));
  res.checks.push_back(collapse_check("fig18", "high_phi_within_20pct",
                                      "at higher volume fractions (phi >= 0.3) every component is within +-20 % of the "
                                      "mean normal stress",
                                      high, 0.2, "the paper's +-20 %", 3, high_dom));
  const SlopeFit f = lin_slope(zphi, zval, zse);
  Mean m;
  m.value = f.slope, m.se = f.se, m.n = f.n;
  if (f.n < 3) m.n = 0;
  res.checks.push_back(sign_check("fig18", "anisotropy_grows_as_phi_falls",
                                  "the anisotropy increases as phi decreases: sigma_zz/((1/3)tr sigma) falls with phi",
                                  m, -1, "weighted straight-line slope of the zz ratio against phi over all runs", dom));
  res.panels.push_back(std::move(p));
  return res;
}

}  // namespace cgcm::figures
