// Figure 13: coordination number Z vs T/v_t^2 for phi bins, Bo* = 960, Fr_p = 65, <phi> = 0.3.
// Source: bins_phi_T.csv (Z per bin). No model line (the paper draws none).
#include <fmt/format.h>

#include "figures/panels/figures.hpp"
#include "figures/panels/helpers.hpp"

namespace cgcm::figures {

FigureResult figure_13(const Context& ctx) {
  FigureResult res;
  const Selector s = cohesive(960.0);
  const auto [src, t] = ctx.first_table(s, "bins_phi_T.csv");
  if (!t) {
    res.skipped.push_back(skipped_msg("fig13", s));
    return res;
  }
  const RunEntry& r = *src;
  const double vt2 = r.c.v_t * r.c.v_t;
  // A fluidized run only: a static clump's Z does not respond to T (helpers.hpp fluidization).
  Domain dom = cohesive_domain("phi bins 0.105-0.525, >= 3 T bins each"), dom_low = cohesive_domain("two lowest T bins, phi < 0.45");
  dom.admit(ctx, r), dom_low.admit(ctx, r);
  Panel p = make_panel("fig13", "Fig. 13: average coordination number vs dimensionless granular temperature, Bo* = 960",
                       {{"phi", "1"}, {"T_over_vt2", "1"}, {"Z", "1"}, {"Z_se", "1"}}, "T / v_t^2", "Z", true, false);
  p.data.meta = source_meta(r, 3, "bins_phi_T.csv", *t);
  const std::vector<double> phis{0.105, 0.195, 0.315, 0.405, 0.465, 0.525};
  std::vector<double> sl, sls;
  for (std::size_t k = 0; k < phis.size(); ++k) {
    const long g = phi_group_near(*t, phis[k]);
    if (g < 0) continue;
    std::vector<double> x, y, se;
    for (std::size_t i : rows_where(*t, "i_phi", g)) {
      p.data.rows.push_back({static_cast<double>(k), at(*t, i, "phi"), at(*t, i, "T") / vt2, at(*t, i, "Z"),
                             at(*t, i, "Z_se")});
      x.push_back(std::log10(at(*t, i, "T"))), y.push_back(at(*t, i, "Z")), se.push_back(at(*t, i, "Z_se"));
    }
    const SlopeFit f = lin_slope(x, y, se);
    if (f.n >= 3 && f.ok && std::isfinite(f.se)) sl.push_back(f.slope), sls.push_back(f.se);
    p.series.push_back({false, "T_over_vt2", "Z", "Z_se", static_cast<double>(k), fmt::format("phi = {:g}", phis[k]),
                        "points", static_cast<int>(k) + 1});
  }
  Mean m = weighted_mean(sl, sls);
  if (m.n < 2) m.n = 0;
  res.checks.push_back(sign_check("fig13", "Z_falls_with_T", "at a given phi, increasing T lowers Z", m, -1,
                                  "weighted mean over phi bins of dZ/dlog10 T (straight-line fits, >= 3 T bins each)", dom));
  // Z rises with phi at low T: the two lowest T bins, phi < 0.45.
  std::map<long, std::vector<std::size_t>> byT = group_rows(*t, "i_T");
  std::vector<double> ps, pss;
  int used = 0;
  for (const auto& [iT, rows] : byT) {
    if (used == 2) break;
    std::vector<double> x, y, se;
    for (std::size_t i : rows) {
      if (at(*t, i, "phi") >= 0.45 || !dom_low.contains_phi(at(*t, i, "phi"))) continue;
      x.push_back(at(*t, i, "phi")), y.push_back(at(*t, i, "Z")), se.push_back(at(*t, i, "Z_se"));
    }
    const SlopeFit f = lin_slope(x, y, se);
    if (f.n < 3 || !f.ok || !std::isfinite(f.se)) continue;
    ps.push_back(f.slope), pss.push_back(f.se);
    ++used;
  }
  Mean mp = weighted_mean(ps, pss);
  res.checks.push_back(sign_check("fig13", "Z_rises_with_phi_at_low_T", "at low T, Z increases with phi", mp, +1,
                                  "weighted mean of dZ/dphi (phi < 0.45) in the two lowest T bins with >= 3 phi bins",
                                  dom_low));
  res.panels.push_back(std::move(p));
  return res;
}

}  // namespace cgcm::figures
