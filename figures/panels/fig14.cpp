// Figure 14: (d^2/F_coh^max)(p - rho_s H(phi) T) vs phi in the low-T region (T < T_c(phi)/10,
// where the kinetic part is under a tenth of the cohesive correction), cohesive runs Fr_p = 65,
// <phi> = 0.3 (Bo* = 96 and 960); eq. (3.26) solid (phi < phi_a), eq. (3.27) dashed (phi >= phi_a).
// Source: pressure.csv.
#include <fmt/format.h>

#include "closures/cohesive.hpp"
#include "figures/panels/figures.hpp"
#include "figures/panels/helpers.hpp"

namespace cgcm::figures {

namespace {

// The model's zero above phi_a (0.001 steps up to 0.58); `otherwise` when there is none.
double model_zero(const closures::Parameters& pr, double otherwise) {
  for (double f = pr.phi_a; f < 0.58; f += 0.001) {
    if (closures::cohesive_pressure(f, 0.0, pr) > 0.0) return f;
  }
  return otherwise;
}

// The scaled low-T correction of eqs. (3.26) (series 0, phi < phi_a) and (3.27) (series 1).
void add_model_curves(Panel& p, const closures::Parameters& q) {
  const double F = closures::cohesive_force_max(q) / (q.d * q.d);
  auto excess = [&](double f) { return (closures::cohesive_pressure(f, 0.0, q) - closures::pressure(f, 0.0, q)) / F; };
  add_curve(*p.curves, 0, grid(0.0, q.phi_a, 40, false), excess);
  add_curve(*p.curves, 1, grid(q.phi_a, 0.58, 80, false), excess);
  p.series.push_back({true, "phi", "excess_scaled", "", 0, "eq. (3.26)", "lines", 0});
  p.series.push_back({true, "phi", "excess_scaled", "", 1, "eq. (3.27)", "dashed", 0});
}

}  // namespace

FigureResult figure_14(const Context& ctx) {
  FigureResult res;
  Panel p = make_panel("fig14", "Fig. 14: scaled pressure contributed from cohesion vs phi (low T)",
                       {{"phi", "1"}, {"T_over_vt2", "1"}, {"excess_scaled", "1"}, {"excess_scaled_se", "1"},
                        {"model", "1"}},
                       "phi", "(d^2 / F_coh^max) (p - rho_s H(phi) T)", false, false);
  p.data.meta.push_back("rows: bins with T < T_c(phi)/10, T_c = |p_coh(phi, 0)|/(rho_s H(phi)) (Table 2)");
  std::vector<double> lo, los, hi, his;
  std::vector<RatioGroup> groups;
  int k = 0;
  std::optional<closures::Parameters> pr0;
  double phi0 = nan;
  // Fluidized runs only (helpers.hpp fluidization): a static clump's bins are drawn but not
  // tested; bins outside 0.1 <= phi <= 0.6 neither (at phi ~ 0.61 the model is capped at phi_c).
  Domain dom = cohesive_domain("T < T_c(phi)/10");
  Domain dom_lo = dom, dom_hi = dom;
  dom_lo.rows += ", phi <= phi_a", dom_hi.rows += ", phi >= 0.42";
  for (double bo : {960.0, 96.0}) {
    const Selector s = cohesive(bo);
    const auto runs = ctx.select(s);
    const CsvTable* t = runs.empty() ? nullptr : ctx.table(*runs.front(), 3, "pressure.csv");
    if (!t) continue;
    const RunEntry& r = *runs.front();
    const bool tested = dom.admit(ctx, r);
    dom_lo.admit(ctx, r), dom_hi.admit(ctx, r);
    const auto pr = r.params();
    if (!pr0) pr0 = pr;
    const double sc = r.F_coh_max() / (r.c.d * r.c.d);
    for (const auto& m : source_meta(r, 3, "pressure.csv", *t)) p.data.meta.push_back(m);
    phi0 = model_zero(pr, phi0);
    for (const auto& [g, rows] : group_rows(*t, "i_phi")) {
      RatioGroup rg;
      for (std::size_t i : rows) {
        const double phi = at(*t, i, "phi"), T = at(*t, i, "T");
        if (!(T < cohesive_T(phi, pr) / 10)) continue;
        const double kin = at(*t, i, "rho_s") * closures::pressure_factor(phi, pr) * T;
        const double v = (at(*t, i, "p") - kin) / sc, se = at(*t, i, "p_se") / sc;
        const double model = (closures::cohesive_pressure(phi, T, pr) - closures::pressure(phi, T, pr)) /
                             (closures::cohesive_force_max(pr) / (pr.d * pr.d));
        p.data.rows.push_back({static_cast<double>(k), phi, T / (r.c.v_t * r.c.v_t), v, se, model});
        if (!tested) continue;
        if (phi <= pr.phi_a && dom.contains_phi(phi)) lo.push_back(v), los.push_back(se);
        if (phi >= 0.42 && dom.contains_phi(phi)) hi.push_back(v), his.push_back(se);
        rg.label = fmt::format("{} phi {:.3f}", r.name, phi);
        rg.phi = phi;  // one phi bin
        if (!(std::abs(phi - phi0) < 0.05)) {
          rg.r.push_back(v / model), rg.se.push_back(se / std::abs(model)), rg.count.push_back(count_at(*t, i));
        }
      }
      if (!rg.r.empty()) groups.push_back(rg);
    }
    p.series.push_back({false, "phi", "excess_scaled", "excess_scaled_se", static_cast<double>(k), run_label(r), "points", k + 1});
    ++k;
  }
  if (k == 0) {
    res.skipped.push_back(skipped_msg("fig14", cohesive(960.0), " (or Bo* = 96)"));
    return res;
  }
  p.curves = curve_table("Fig. 14: eq. (3.26) (series 0, phi < phi_a) and eq. (3.27) (series 1, phi >= phi_a)",
                         {"phi", "1"}, {"excess_scaled", "1"});
  add_model_curves(p, *pr0);
  res.checks.push_back(sign_check("fig14", "negative_below_phi_a",
                                  "for phi < phi_a = 0.2 the cohesive correction is negative (attraction lowers p)",
                                  weighted_mean(lo, los), -1, "weighted mean of the low-T bins with phi <= phi_a", dom_lo));
  res.checks.push_back(sign_check("fig14", "positive_at_high_phi",
                                  "above phi_a the correction rises again and changes sign (force chains raise p)",
                                  weighted_mean(hi, his), +1, "weighted mean of the low-T bins with phi >= 0.42", dom_hi));
  res.checks.push_back(collapse_check("fig14", "eq3.26_3.27",
                                      "the low-T correction follows eqs. (3.26)-(3.27) for both Bond numbers", groups, 0.5,
                                      "alpha_coh1, alpha_coh2 and phi_a are one- or two-figure fits; bins within 0.05 of "
                                      "the model's zero (phi ~ 0.37), where a ratio means nothing, are left out",
                                      3, dom));
  res.panels.push_back(std::move(p));
  return res;
}

}  // namespace cgcm::figures
