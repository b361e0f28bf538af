// Figure 6: mu_s/(rho_s d v_t) vs T/v_t^2 for slip velocities u_slip/v_t at phi = 0.465,
// Fr_p = 286, <phi> = 0.3; slopes 1 (low T) and 1/2 (high T) dashed. Source:
// bins_phi_T_uslip.csv, mu_s = <tau:2S>/<2S:2S> per bin (the ratio estimate of eq. 3.9).
// slip_figure() also draws Figure 8 (fig08.cpp).
#include <algorithm>
#include <fmt/format.h>

#include "figures/panels/figures.hpp"
#include "figures/panels/helpers.hpp"

namespace cgcm::figures {

namespace {

// The bins at phi = 0.465 split by regime (low T below the model crossover / regime_margin,
// high T above it times regime_margin), and each row of the panel by T bin (i_T -> (row, value)).
struct SlipPoints {
  std::vector<double> xl, yl, sl, xh, yh, sh;
  std::map<long, std::vector<std::pair<std::size_t, double>>> by_T;
};

// The bins of phi group g by slip bin (series = i_u_slip): mu_s = <tau:2S>/<2S:2S> (shear) or
// the production, scaled; as panel rows and regime points.
SlipPoints slip_points(Panel& p, const CsvTable& t, long g, bool shear, const closures::Parameters& pr, double vt,
                       double d, const std::string& yname) {
  SlipPoints sp;
  auto &xl = sp.xl, &yl = sp.yl, &sl = sp.sl, &xh = sp.xh, &yh = sp.yh, &sh = sp.sh;
  auto& by_T = sp.by_T;
  std::map<long, std::vector<std::size_t>> by_slip;
  for (std::size_t i : rows_where(t, "i_phi", g)) by_slip[std::lround(at(t, i, "i_u_slip"))].push_back(i);
  for (const auto& [is, rows] : by_slip) {
    double ubar = nan;
    for (std::size_t i : rows) {
      const double rho = at(t, i, "rho_s"), T = at(t, i, "T");
      double y, se;
      if (shear) {
        y = at(t, i, "tau_2S") / at(t, i, "2S_2S");
        se = ratio_se(at(t, i, "tau_2S"), at(t, i, "tau_2S_se"), at(t, i, "2S_2S"), at(t, i, "2S_2S_se"));
        y /= rho * d * vt, se /= rho * d * vt;
      } else {
        y = at(t, i, "production") * d / (rho * vt * vt * vt);
        se = at(t, i, "production_se") * d / (rho * vt * vt * vt);
      }
      ubar = at(t, i, "u_slip") / vt;
      p.data.rows.push_back({static_cast<double>(is), at(t, i, "phi"), ubar, T / (vt * vt), y, se, at(t, i, "count")});
      const double Tx = shear ? crossover_T_mu(at(t, i, "phi"), pr) : crossover_T_J(at(t, i, "phi"), pr);
      if (T < Tx / regime_margin) xl.push_back(T / (vt * vt)), yl.push_back(y), sl.push_back(se);
      if (T > Tx * regime_margin) xh.push_back(T / (vt * vt)), yh.push_back(y), sh.push_back(se);
      by_T[std::lround(at(t, i, "i_T"))].push_back({p.data.rows.size() - 1, y});
    }
    p.series.push_back({false, "T_over_vt2", yname, yname + "_se", static_cast<double>(is),
                        fmt::format("u_slip/v_t = {:.3g}", ubar), "points", -1});
  }
  return sp;
}

// u_slip independence: each bin relative to the mean over slip bins at its T, grouped by slip bin.
std::vector<RatioGroup> slip_groups_by_T(const Panel& p, const SlipPoints& sp) {
  std::map<long, RatioGroup> slip_groups;
  for (const auto& [iT, items] : sp.by_T) {
    if (items.size() < 2) continue;
    std::vector<double> v, se;
    for (const auto& [row, y] : items) v.push_back(y), se.push_back(p.data.rows[row][5]);
    const Mean m = weighted_mean(v, se);
    for (const auto& [row, y] : items) {
      auto& rg = slip_groups[std::lround(p.data.rows[row][0])];
      rg.label = fmt::format("u_slip bin {}", std::lround(p.data.rows[row][0]));
      rg.r.push_back(y / m.value);
      rg.se.push_back(p.data.rows[row][5] / m.value);
      rg.count.push_back(p.data.rows[row][6]);  // the (phi, T, u_slip) bin's cell samples
    }
  }
  std::vector<RatioGroup> sg;
  for (auto& [k, rg] : slip_groups) sg.push_back(rg);
  return sg;
}

// The dashed slope lines of both regimes (series 98, 99).
void slip_slope_lines(Panel& p, const SlipPoints& sp, const std::string& yname, double s_lo, double s_hi) {
  const auto &xl = sp.xl, &yl = sp.yl, &xh = sp.xh, &yh = sp.yh;
  if (!xl.empty()) {
    const double lo = *std::min_element(xl.begin(), xl.end()), hi = *std::max_element(xl.begin(), xl.end());
    add_slope_line(*p.curves, 98, lo, hi, lo, yl[std::distance(xl.begin(), std::min_element(xl.begin(), xl.end()))], s_lo);
    p.series.push_back({true, "T_over_vt2", yname, "", 98, fmt::format("slope {:g}", s_lo), "dashed", 0});
  }
  if (!xh.empty()) {
    const auto it = std::max_element(xh.begin(), xh.end());
    const double lo = *std::min_element(xh.begin(), xh.end()), hi = *it;
    add_slope_line(*p.curves, 99, lo, hi, hi, yh[std::distance(xh.begin(), it)], s_hi);
    p.series.push_back({true, "T_over_vt2", yname, "", 99, fmt::format("slope {:g}", s_hi), "dashed", 0});
  }
}

}  // namespace

FigureResult slip_figure(const Context& ctx, bool shear) {
  FigureResult res;
  const std::string id = shear ? "fig06" : "fig08";
  const Selector s = non_cohesive(286.0, 0.3);
  const auto [src, t] = ctx.first_table(s, "bins_phi_T_uslip.csv");
  if (!t) {
    res.skipped.push_back(skipped_msg(id, s, " and a (phi, T, u_slip) binning (bins_phi_T_uslip.csv: gas-coupled runs)"));
    return res;
  }
  const RunEntry& r = *src;
  const auto pr = r.params();
  const double vt = r.c.v_t, d = r.c.d;
  const std::string yname = shear ? "mu_s_over_rho_s_d_vt" : "production_d_over_rho_s_vt3";
  Panel p = make_panel(id,
                       shear ? "Fig. 6: dimensionless shear viscosity vs dimensionless granular temperature, phi = 0.465"
                             : "Fig. 8: dimensionless PTE production by shear vs dimensionless granular temperature, phi = 0.465",
                       {{"phi", "1"}, {"u_slip_over_vt", "1"}, {"T_over_vt2", "1"}, {yname, "1"}, {yname + "_se", "1"},
                        {"count", "1"}},
                       "T / v_t^2", shear ? "mu_s / (rho_s d v_t)" : "-sigma:grad(u_s) d / (rho_s v_t^3)", true, true);
  p.data.meta = source_meta(r, 3, "bins_phi_T_uslip.csv", *t);
  const double s_lo = shear ? 1.0 : 2.0, s_hi = shear ? 0.5 : 1.5;
  p.curves = curve_table(fmt::format("{} dashed lines: slopes {:g} (low T) and {:g} (high T)", id, s_lo, s_hi),
                         {"T_over_vt2", "1"}, {yname, "1"});
  const long g = phi_group_near(*t, 0.465);
  const SlipPoints sp = g >= 0 ? slip_points(p, *t, g, shear, pr, vt, d, yname) : SlipPoints{};
  const std::string why_lo = "allowance for the smooth crossover the sharp min() of Table 2 does not have; bins within a "
                             "factor 2 of the model crossover are left out";
  res.checks.push_back(slope_check(id, "low_T_slope", fmt::format("low-T regime: slope {:g}", s_lo), sp.xl, sp.yl, sp.sl,
                                   s_lo, 0.15, why_lo));
  res.checks.push_back(slope_check(id, "high_T_slope", fmt::format("high-T regime: slope {:g}", s_hi), sp.xh, sp.yh,
                                   sp.sh, s_hi, 0.15, why_lo));
  res.checks.push_back(collapse_check(id, "u_slip_independent",
                                      "u_slip affects the quantity minimally: every slip bin agrees with the mean over "
                                      "slip bins at the same T",
                                      slip_groups_by_T(p, sp), 0.3, "'minimally' read as within 30 %", 2));
  slip_slope_lines(p, sp, yname, s_lo, s_hi);
  res.panels.push_back(std::move(p));
  return res;
}

FigureResult figure_06(const Context& ctx) { return slip_figure(ctx, true); }

}  // namespace cgcm::figures
