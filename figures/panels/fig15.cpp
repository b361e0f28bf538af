// Figure 15: shear stress tau = mu_s gammadot over rho_s v_t^2 vs T/v_t^2 for phi bins,
// Fr_p = 65, <phi> = 0.3: (a) non-cohesive, (b) Bo* = 960, (c) Bo* = 96. The model at each bin
// (eq. 3.29 with the bin's gammadot; mu_s^* gammadot for (a)) is drawn as a line per phi bin.
// Source: shear_viscosity.csv (mu_s ratio estimate x the bin mean gammadot).
#include <fmt/format.h>

#include "closures/cohesive.hpp"
#include "figures/panels/figures.hpp"
#include "figures/panels/helpers.hpp"

namespace cgcm::figures {

namespace {
void panel(const Context& ctx, double bo, const std::string& id, FigureResult& res) {
  const Selector s = cohesive(bo);
  const auto [src, t] = ctx.first_table(s, "shear_viscosity.csv");
  if (!t) {
    res.skipped.push_back(skipped_msg(id, s));
    return;
  }
  const RunEntry& r = *src;
  const auto pr = r.params();
  const double vt2 = r.c.v_t * r.c.v_t;
  // Cohesive panels need a fluidized run (helpers.hpp fluidization); the non-cohesive one the phi range.
  // The non-cohesive one the phi range and a suspension (a slug's groups are outside).
  Domain dom = bo == 0 ? Domain{} : cohesive_domain(), dom_plateau = cohesive_domain(
      "phi = 0.465, x = alpha_w rho_s T/tau_y < 0.1 and tau_y W(x)/x > 10 mu_s^* gammadot");
  if (bo == 0) dom.exclude_slugs(ctx, {&r});
  dom.admit(ctx, r), dom_plateau.admit(ctx, r);
  Panel p = make_panel(id, fmt::format("Fig. 15: dimensionless shear stress vs dimensionless T, {}",
                                       bo == 0 ? std::string("non-cohesive") : fmt::format("Bo* = {:g}", bo)),
                       {{"phi", "1"}, {"T_over_vt2", "1"}, {"tau_over_rho_s_vt2", "1"}, {"tau_over_rho_s_vt2_se", "1"},
                        {"model", "1"}},
                       "T / v_t^2", "mu_s gammadot / (rho_s v_t^2)", true, true);
  p.data.meta = source_meta(r, 3, "shear_viscosity.csv", *t);
  p.data.meta.push_back(bo == 0 ? "model: mu_s^* gammadot, Table 2 (eq. 3.13)"
                                : "model: mu_s^* gammadot + tau_y W(x)/x, eq. (3.29), with the bin's gammadot");
  const std::vector<double> phis{0.105, 0.195, 0.315, 0.405, 0.465};
  std::vector<RatioGroup> groups;
  std::vector<double> lx, ly, ls;
  for (std::size_t k = 0; k < phis.size(); ++k) {
    const long g = phi_group_near(*t, phis[k]);
    if (g < 0) continue;
    RatioGroup rg{fmt::format("{} phi {:g}", r.name, phis[k]), {}, {}, phis[k], {}};
    for (std::size_t i : rows_where(*t, "i_phi", g)) {
      const double phi = at(*t, i, "phi"), T = at(*t, i, "T"), gd = at(*t, i, "gamma_dot"), rho = at(*t, i, "rho_s");
      const double v = at(*t, i, "mu_s") * gd, se = at(*t, i, "mu_s_se") * gd;
      const double model = closures::cohesive_shear_stress(phi, T, gd, pr);
      p.data.rows.push_back({static_cast<double>(k), phi, T / vt2, v / (rho * vt2), se / (rho * vt2), model / (pr.rho_s * vt2)});
      rg.r.push_back(v / model), rg.se.push_back(se / model), rg.count.push_back(count_at(*t, i));
      if (bo > 0 && k == 4) {
        const double ex = closures::cohesive_excess_shear_stress(phi, T, pr);
        if (closures::fluidity_argument(phi, T, pr) < 0.1 && ex > 10 * closures::shear_viscosity(phi, T, pr) * gd) {
          lx.push_back(T), ly.push_back(v), ls.push_back(se);
        }
      }
    }
    groups.push_back(rg);
    p.series.push_back({false, "T_over_vt2", "tau_over_rho_s_vt2", "tau_over_rho_s_vt2_se", static_cast<double>(k),
                        fmt::format("phi = {:g}", phis[k]), "points", static_cast<int>(k) + 1});
    p.series.push_back({false, "T_over_vt2", "model", "", static_cast<double>(k),
                        fmt::format("model, phi = {:g}", phis[k]), "dotted", static_cast<int>(k) + 1});
  }
  res.checks.push_back(collapse_check(id, bo == 0 ? "mu_s_star" : "eq3.29",
                                      bo == 0 ? "the non-cohesive shear stress follows mu_s^* gammadot (Table 2)"
                                              : "the cohesive shear stress follows eq. (3.29)",
                                      groups, 0.3, "the viscosity coefficients and f_phi are fits of one to three figures",
                                      2, dom));
  if (bo > 0) {
    res.checks.push_back(slope_check(id, "low_T_plateau", "at low T the shear stress becomes T independent (phi = 0.465)",
                                     lx, ly, ls, 0.0, 0.1,
                                     "bins with x = alpha_w rho_s T/tau_y < 0.1 and tau_y W(x)/x > 10 mu_s^* gammadot",
                                     dom_plateau));
  }
  res.panels.push_back(std::move(p));
}
}  // namespace

FigureResult figure_15(const Context& ctx) {
  FigureResult res;
  panel(ctx, 0.0, "fig15a", res);
  panel(ctx, 960.0, "fig15b", res);
  panel(ctx, 96.0, "fig15c", res);
  return res;
}

}  // namespace cgcm::figures
