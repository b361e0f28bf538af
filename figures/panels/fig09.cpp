// Figure 9: scaled PTE production -sigma:grad u_s vs phi for every non-cohesive run, (phi, T)
// bins (shear_viscosity.csv production). (a) high-T bins (T > 2 T_J, T_J: J_coll,g = J_0) as
// production d/(rho_s T^1.5), eq. (3.15) dashed; (b) low-T bins (T < T_J/2) as
// production d^2/(rho_s T^2 sqrt(d/g)), eq. (3.22) dashed.
#include "closures/non_cohesive.hpp"
#include "figures/panels/figures.hpp"
#include "figures/panels/helpers.hpp"

namespace cgcm::figures {

FigureResult figure_09(const Context& ctx) {
  FigureResult res;
  VsPhiSpec a;
  a.id = "fig09a";
  a.title = "Fig. 9(a): scaled PTE production vs phi, high-T regime";
  a.ylabel = "-sigma:grad(u_s) d / (rho_s T^1.5)";
  a.yname = "production_d_over_rho_s_T1.5";
  a.file = "shear_viscosity.csv";
  a.value = [](const CsvTable& t, std::size_t i) { return std::pair{at(t, i, "production"), at(t, i, "production_se")}; };
  a.scale = [](double, double T, const RunEntry& r) { return r.c.rho_p * T * std::sqrt(T) / r.c.d; };
  a.model = [](double f, const closures::Parameters& p) {
    return closures::dissipation_J0(f, 1.0, closures::effective_restitution(p), p) * p.d / p.rho_s;
  };
  a.keep = [](double f, double T, const closures::Parameters& p) { return T > regime_margin * crossover_T_J(f, p); };
  a.keep_text = "high-T bins, T > 2 T_J where J_coll,g(T_J) = J_0(T_J) (Table 2)";
  a.model_label = "eq. (3.15)";
  a.check_name = "J_MKT_eq3.15";
  a.claim = "high-T production collapses onto J_coll,MKT, eq. (3.15)";
  a.why = "the local balance (3.14) is approximate and e_eff (3.16) a fit; bins within a factor 2 of the crossover are "
          "left out";
  a.tol = 0.3;
  vs_phi_panel(ctx, non_cohesive(), a, res);

  VsPhiSpec b = a;
  b.id = "fig09b";
  b.title = "Fig. 9(b): scaled PTE production vs phi, low-T regime";
  b.ylabel = "-sigma:grad(u_s) d^2 / (rho_s T^2 sqrt(d/g))";
  b.yname = "production_d2_over_rho_s_T2_sqrt_d_over_g";
  b.scale = [](double, double T, const RunEntry& r) { return r.c.rho_p * T * T * std::sqrt(r.c.d / r.c.g) / (r.c.d * r.c.d); };
  b.model = [](double f, const closures::Parameters& p) {
    return closures::dissipation_gravitational(f, 1.0, closures::effective_restitution(p), p) * p.d * p.d /
           (p.rho_s * std::sqrt(p.d / p.g));
  };
  b.keep = [](double f, double T, const closures::Parameters& p) { return T < crossover_T_J(f, p) / regime_margin; };
  b.keep_text = "low-T bins, T < T_J/2";
  b.model_label = "eq. (3.22)";
  b.check_name = "J_g_eq3.22";
  b.claim = "low-T production collapses onto eqs. (3.21)-(3.22) for all Fr_p";
  vs_phi_panel(ctx, non_cohesive(), b, res);
  return res;
}

}  // namespace cgcm::figures
