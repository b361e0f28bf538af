// Figure 2: (1/3) tr sigma / (rho_s v_t^2) vs d div u_s / v_t for two (phi, T) bins
// (phi = 0.315 and 0.435), Fr_p = 799, <phi> = 0.1, with the straight lines fitted to the
// compaction (div < 0) and dilation (div > 0) segments (dashed). Source: bins_phi_T_div.csv.
#include <algorithm>
#include <fmt/format.h>

#include "figures/analysis/least_squares.hpp"
#include "figures/panels/figures.hpp"
#include "figures/panels/helpers.hpp"

namespace cgcm::figures {

namespace {
// chi2 quantile at 99.9 % for dof 1..10 (tables); beyond, Wilson-Hilferty.
double chi2_999(std::size_t dof) {
  static const double q[] = {0, 10.83, 13.82, 16.27, 18.47, 20.52, 22.46, 24.32, 26.12, 27.88, 29.59};
  if (dof <= 10) return q[dof];
  const double k = static_cast<double>(dof), z = 3.09;
  const double a = 1.0 - 2.0 / (9.0 * k) + z * std::sqrt(2.0 / (9.0 * k));
  return k * a * a * a;
}

// The T bin of phi group g with the most div bins (ties: the largest count): its rows.
std::vector<std::size_t> richest_T_bin(const CsvTable& t, long g) {
  std::map<long, std::vector<std::size_t>> byT;
  for (std::size_t i : rows_where(t, "i_phi", g)) byT[std::lround(at(t, i, "i_T"))].push_back(i);
  long best = -1;
  double best_score = -1;
  for (const auto& [iT, rows] : byT) {
    double c = 0;
    for (std::size_t i : rows) c += at(t, i, "count");
    const double score = static_cast<double>(rows.size()) * 1e12 + c;
    if (score > best_score) best_score = score, best = iT;
  }
  return byT[best];
}

// The bins of one T bin, scaled, as panel rows (series k) and split into the compaction
// (div bin entirely < 0) and dilation (entirely > 0) segments.
struct Segments {
  std::vector<double> xc, yc, sc, xd, yd, sd;
  double Tbar = 0.0;  // T / v_t^2 of the bin
};
Segments segments(Panel& p, const CsvTable& t, const std::vector<std::size_t>& rows, std::size_t k, double vt,
                  double d) {
  Segments g;
  for (std::size_t i : rows) {
    const double rho = at(t, i, "rho_s");
    const double x = at(t, i, "div_u_s") * d / vt, y = at(t, i, "p") / (rho * vt * vt),
                 se = at(t, i, "p_se") / (rho * vt * vt);
    g.Tbar = at(t, i, "T") / (vt * vt);
    p.data.rows.push_back({static_cast<double>(k), at(t, i, "phi"), g.Tbar, x, y, se, at(t, i, "count")});
    if (at(t, i, "div_u_s_hi") <= 0.0) g.xc.push_back(x), g.yc.push_back(y), g.sc.push_back(se);
    if (at(t, i, "div_u_s_lo") > 0.0) g.xd.push_back(x), g.yd.push_back(y), g.sd.push_back(se);
  }
  return g;
}

// The dashed fit lines of both segments (series 10 k, 10 k + 1).
void add_fit_lines(Panel& p, const analysis::LinearFit& fc, const analysis::LinearFit& fd, const Segments& g,
                   std::size_t k, double phi) {
  int seg = 0;
  for (const auto* f : {&fc, &fd}) {
    const auto& xs = seg == 0 ? g.xc : g.xd;
    const double lo = seg == 0 ? *std::min_element(xs.begin(), xs.end()) : 0.0;
    const double hi = seg == 0 ? 0.0 : *std::max_element(xs.begin(), xs.end());
    add_curve(*p.curves, 10.0 * static_cast<double>(k) + seg, grid(lo, hi, 2, false),
              [f](double x) { return f->intercept + f->slope * x; });
    p.series.push_back({true, "d_div_over_vt", "trace_over_rho_s_vt2", "", 10.0 * static_cast<double>(k) + seg,
                        fmt::format("fit, {} (phi = {:g})", seg == 0 ? "compaction" : "dilation", phi), "dashed",
                        static_cast<int>(k) + 1});
    ++seg;
  }
}

// Linearity of one phi bin (series k): chi2 of both straight-line fits below their 99.9 %
// quantile and both slopes negative (mu_b > 0).
void linearity(Panel& p, FigureResult& res, const CsvTable& t, double phi, std::size_t k, double vt, double d) {
  const std::string name = fmt::format("linear_phi{:g}", phi);
  const std::string claim =
      fmt::format("tr sigma is linear in div u_s on each of the compaction and dilation segments (phi = {:g})", phi);
  const long g = phi_group_near(t, phi);
  if (g < 0) {
    res.checks.push_back(not_enough("fig02", name, claim, "", "no bins at this phi"));
    return;
  }
  const Segments sg = segments(p, t, richest_T_bin(t, g), k, vt, d);
  p.series.push_back({false, "d_div_over_vt", "trace_over_rho_s_vt2", "trace_over_rho_s_vt2_se",
                      static_cast<double>(k), fmt::format("phi = {:g}, T/v_t^2 = {:.3g}", phi, sg.Tbar), "points",
                      static_cast<int>(k) + 1});
  const std::string tol =
      "chi2 of each straight-line fit (bin se) below its 99.9 % quantile, >= 3 bins per segment; and both slopes "
      "negative at 3 se (mu_b > 0)";
  if (sg.xc.size() < 3 || sg.xd.size() < 3) {
    res.checks.push_back(not_enough("fig02", name, claim, tol,
                                    fmt::format("{} compaction and {} dilation bins", sg.xc.size(), sg.xd.size())));
    return;
  }
  const auto fc = analysis::fit_line(sg.xc, sg.yc, sg.sc), fd = analysis::fit_line(sg.xd, sg.yd, sg.sd);
  add_fit_lines(p, fc, fd, sg, k, phi);
  Check c{"fig02", name, claim, tol};
  if (!fc.weighted || !fd.weighted) {
    res.checks.push_back(not_enough("fig02", name, claim, tol, "a bin without se (one snapshot)"));
    return;
  }
  const double qc = chi2_999(fc.dof), qd = chi2_999(fd.dof);
  c.statistic = std::max(fc.chi2 / qc, fd.chi2 / qd);
  c.threshold = 1.0;
  const bool neg = fc.slope + 3 * fc.se_slope < 0 && fd.slope + 3 * fd.se_slope < 0;
  c.status = c.statistic <= 1.0 && neg ? Status::pass : Status::fail;
  c.detail = fmt::format("compaction chi2 {:.2f} (dof {}, q99.9 {:.2f}), slope {:.3g} +- {:.2g}; dilation chi2 {:.2f} "
                         "(dof {}, q99.9 {:.2f}), slope {:.3g} +- {:.2g}",
                         fc.chi2, fc.dof, qc, fc.slope, fc.se_slope, fd.chi2, fd.dof, qd, fd.slope, fd.se_slope);
  res.checks.push_back(with_domain(c, Domain{}));
}

}  // namespace

FigureResult figure_02(const Context& ctx) {
  FigureResult res;
  const Selector s = non_cohesive(799.0, 0.1);
  const auto [src, t] = ctx.first_table(s, "bins_phi_T_div.csv");
  if (!t) {
    res.skipped.push_back(skipped_msg("fig02", s));
    return res;
  }
  const RunEntry& r = *src;
  const double vt = r.c.v_t, d = r.c.d;
  Panel p = make_panel("fig02", "Fig. 2: dimensionless trace of the stress vs dimensionless rate of dilation",
                       {{"phi", "1"}, {"T_over_vt2", "1"}, {"d_div_over_vt", "1"}, {"trace_over_rho_s_vt2", "1"},
                        {"trace_over_rho_s_vt2_se", "1"}, {"count", "1"}},
                       "d div(u_s) / v_t", "(1/3) tr(sigma) / (rho_s v_t^2)", false, false);
  p.data.meta = source_meta(r, 3, "bins_phi_T_div.csv", *t);
  p.curves = curve_table("Fig. 2 dashed lines: weighted straight-line fits, compaction and dilation separately",
                         {"d_div_over_vt", "1"}, {"trace_over_rho_s_vt2", "1"});
  const std::vector<double> phis{0.315, 0.435};
  for (std::size_t k = 0; k < phis.size(); ++k) linearity(p, res, *t, phis[k], k, vt, d);
  res.panels.push_back(std::move(p));
  return res;
}

}  // namespace cgcm::figures
