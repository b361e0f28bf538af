// Figure 16: excess shear stress (d^2/F_coh^max)(mu_s - mu_s^*) gammadot vs phi, one series per
// T bin, Bo* = 960, Fr_p = 65, <phi> = 0.3; (a) raw, (b) times x/W(x), x = alpha_w rho_s T/tau_y,
// with eq. (3.31) (d^2/F) tau_y solid. mu_s^* is the non-cohesive Table 2 viscosity (eq. 3.13)
// at the bin's (phi, T), standing for the "corresponding non-cohesive system".
// Source: shear_viscosity.csv (mu_s, gamma_dot).
#include <fmt/format.h>

#include "closures/cohesive.hpp"
#include "closures/lambert_w.hpp"
#include "figures/panels/figures.hpp"
#include "figures/panels/helpers.hpp"

namespace cgcm::figures {

namespace {

// Weighted mean over the phi bins in the domain of d(excess)/d log10 T (bins with >= 3 T bins);
// n = 0 with fewer than two such bins.
Mean agitation_slope(const std::map<long, std::pair<std::vector<double>, std::vector<double>>>& sl,
                     std::map<long, std::vector<double>>& sls, std::map<long, std::pair<double, int>>& phi_sum,
                     const Domain& dom, const CsvTable& t, const closures::Parameters& pr) {
  std::vector<double> slopes, ses;
  for (auto& [k, v] : sl) {
    if (!dom.contains_phi(phi_sum[k].first / phi_sum[k].second)) continue;
    const SlopeFit f = lin_slope(v.first, v.second, sls[k]);
    if (f.n >= 3 && f.ok && std::isfinite(f.se) && std::abs(closures::yield_stress(at(t, 0, "phi"), pr)) > 0) {
      slopes.push_back(f.slope), ses.push_back(f.se);
    }
  }
  Mean m = weighted_mean(slopes, ses);
  if (m.n < 2) m.n = 0;
  return m;
}

}  // namespace

FigureResult figure_16(const Context& ctx) {
  FigureResult res;
  const Selector s = cohesive(960.0);
  const auto [src, t] = ctx.first_table(s, "shear_viscosity.csv");
  if (!t) {
    res.skipped.push_back(skipped_msg("fig16", s));
    return res;
  }
  const RunEntry& r = *src;
  const auto pr = r.params();
  const double F = r.F_coh_max() / (r.c.d * r.c.d), vt2 = r.c.v_t * r.c.v_t;
  // The yield stress is measured in a fluidized run (helpers.hpp fluidization): in a static
  // clump the shear stress stays below tau_y (section 3.2.3), so there is no excess to test.
  Domain dom = cohesive_domain();
  dom.admit(ctx, r);
  Panel a = make_panel("fig16a", "Fig. 16(a): scaled excess shear stress vs phi at different T, Bo* = 960",
                       {{"phi", "1"}, {"T_over_vt2", "1"}, {"excess_scaled", "1"}, {"excess_scaled_se", "1"}}, "phi",
                       "(d^2/F_coh^max)(mu_s - mu_s^*) gammadot", false, true);
  Panel b = make_panel("fig16b", "Fig. 16(b): excess shear stress rescaled by x/W(x), x = alpha_w rho_s T/tau_y",
                       {{"phi", "1"}, {"T_over_vt2", "1"}, {"rescaled", "1"}, {"rescaled_se", "1"}, {"x", "1"}}, "phi",
                       "(d^2/F_coh^max)(mu_s - mu_s^*) gammadot x/W(x)", false, true);
  a.data.meta = b.data.meta = source_meta(r, 3, "shear_viscosity.csv", *t);
  a.data.meta.push_back("mu_s^*: Table 2 non-cohesive viscosity min(mu_s,g, mu_s,c) at the bin's (phi, T); series = i_T");
  b.data.meta = a.data.meta;
  std::map<long, RatioGroup> groups;
  std::map<long, std::pair<std::vector<double>, std::vector<double>>> sl;  // i_phi -> (log10 T, excess)
  std::map<long, std::vector<double>> sls;
  std::map<long, std::pair<double, int>> phi_sum;  // i_phi -> (sum of phi, bins): the group's mean phi
  for (const auto& [iT, rows] : group_rows(*t, "i_T")) {
    double Tb = nan;
    for (std::size_t i : rows) {
      const double phi = at(*t, i, "phi"), T = at(*t, i, "T"), gd = at(*t, i, "gamma_dot");
      Tb = T;
      const double ex = (at(*t, i, "mu_s") - closures::shear_viscosity(phi, T, pr)) * gd / F;
      const double se = at(*t, i, "mu_s_se") * gd / F;
      const double ty = closures::yield_stress(phi, pr);
      const double x = pr.alpha_w * pr.rho_s * T / ty, xw = 1.0 / closures::lambert_w0_over_x(x);
      a.data.rows.push_back({static_cast<double>(iT), phi, T / vt2, ex, se});
      b.data.rows.push_back({static_cast<double>(iT), phi, T / vt2, ex * xw, se * xw, x});
      const long ip = std::lround(at(*t, i, "i_phi"));
      auto& g = groups[ip];
      g.label = fmt::format("phi {:.3f}", phi);
      phi_sum[ip].first += phi, ++phi_sum[ip].second;
      g.r.push_back(ex * xw * F / ty), g.se.push_back(se * xw * F / ty), g.count.push_back(count_at(*t, i));
      sl[ip].first.push_back(std::log10(T)), sl[ip].second.push_back(ex), sls[ip].push_back(se);
    }
    for (Panel* p : {&a, &b}) {
      p->series.push_back({false, "phi", p == &a ? "excess_scaled" : "rescaled", p == &a ? "excess_scaled_se" : "rescaled_se",
                           static_cast<double>(iT), fmt::format("T/v_t^2 = {:.2g}", Tb / vt2), "points", -1});
    }
  }
  b.curves = curve_table("Fig. 16(b) solid line: (d^2/F_coh^max) tau_y = f_phi(phi)/(phi_c - phi), eq. (3.31)",
                         {"phi", "1"}, {"rescaled", "1"});
  add_curve(*b.curves, 0, grid(0.02, 0.58, 100, false),
            [&](double f) { return closures::yield_stress(f, pr) / (closures::cohesive_force_max(pr) / (pr.d * pr.d)); });
  b.series.push_back({true, "phi", "rescaled", "", 0, "eq. (3.31)", "lines", 0});
  std::vector<RatioGroup> gv;
  for (auto& [k, g] : groups) {
    g.phi = phi_sum[k].first / phi_sum[k].second;
    gv.push_back(g);
  }
  res.checks.push_back(collapse_check("fig16b", "tau_y_eq3.31",
                                      "rescaled by x/W(x) the excess shear stress of all T collapses onto tau_y, eq. (3.31)",
                                      gv, 0.3, "f_phi is a cubic fit and alpha_w = 14 a two-figure fit", 3, dom));
  const Mean m = agitation_slope(sl, sls, phi_sum, dom, *t, pr);
  res.checks.push_back(sign_check("fig16a", "weakened_by_agitation",
                                  "the yield-stress excess is weakened by agitation: it falls as T rises at fixed phi", m,
                                  -1, "weighted mean over phi bins of d(excess)/dlog10 T", dom));
  res.panels.push_back(std::move(a));
  res.panels.push_back(std::move(b));
  return res;
}

}  // namespace cgcm::figures
