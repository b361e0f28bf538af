// Figure 10: (a) J_0 d/(rho_s T^1.5) and (b) J_u/(rho_s T) vs phi, intercept and slope of
// -sigma:grad u_s vs div u_s (pte_balance.csv), high-T bins (T > 2 T_J), non-cohesive runs with
// <phi> = 0.3; eq. (3.15) and eq. (3.19) (alpha_Ju = 3.5) dashed.
#include "closures/non_cohesive.hpp"
#include "figures/panels/figures.hpp"
#include "figures/panels/helpers.hpp"

namespace cgcm::figures {

FigureResult figure_10(const Context& ctx) {
  FigureResult res;
  VsPhiSpec a;
  a.id = "fig10a";
  a.title = "Fig. 10(a): rescaled J_0 vs phi";
  a.ylabel = "J_0 d / (rho_s T^1.5)";
  a.yname = "J0_d_over_rho_s_T1.5";
  a.file = "pte_balance.csv";
  a.value = [](const CsvTable& t, std::size_t i) {
    return at(t, i, "J_n") >= 3 ? std::pair{at(t, i, "J_intercept"), at(t, i, "J_intercept_se")} : std::pair{nan, nan};
  };
  a.scale = [](double, double T, const RunEntry& r) { return r.c.rho_p * T * std::sqrt(T) / r.c.d; };
  a.model = [](double f, const closures::Parameters& p) {
    return closures::dissipation_J0(f, 1.0, closures::effective_restitution(p), p) * p.d / p.rho_s;
  };
  a.keep = [](double f, double T, const closures::Parameters& p) { return T > regime_margin * crossover_T_J(f, p); };
  a.keep_text = "high-T bins (T > 2 T_J) with >= 3 div u_s bins in the fit";
  a.model_label = "eq. (3.15)";
  a.check_name = "J0_eq3.15";
  a.claim = "J_0 of different T and Fr_p collapses onto eq. (3.15)";
  a.why = "e_eff (3.16) is a fit and the local balance (3.14) approximate";
  a.tol = 0.3;
  a.count_from_div_bins = true;  // pte_balance.csv has no count: the fit's div bins' cells
  vs_phi_panel(ctx, non_cohesive(std::nullopt, 0.3), a, res);

  VsPhiSpec b = a;
  b.id = "fig10b";
  b.title = "Fig. 10(b): rescaled J_u vs phi";
  b.ylabel = "-J_u / (rho_s T)";
  b.yname = "minus_Ju_over_rho_s_T";
  b.value = [](const CsvTable& t, std::size_t i) {
    return at(t, i, "J_n") >= 3 ? std::pair{-at(t, i, "J_slope"), at(t, i, "J_slope_se")} : std::pair{nan, nan};
  };
  b.scale = [](double, double T, const RunEntry& r) { return r.c.rho_p * T; };
  b.model = [](double f, const closures::Parameters& p) {
    return -closures::dissipation_Ju(f, 1.0, closures::effective_restitution(p), p) / p.rho_s;
  };
  b.model_label = "eq. (3.19), alpha_Ju = 3.5";
  b.check_name = "Ju_eq3.19";
  b.claim = "J_u/(rho_s T) collapses onto eq. (3.19) with alpha_Ju = 3.5";
  b.why = "alpha_Ju = 3.5 is a two-figure fit to a slope with large scatter";
  b.tol = 0.35;
  vs_phi_panel(ctx, non_cohesive(std::nullopt, 0.3), b, res);
  res.notes.push_back("fig10b: plotted as -J_u/(rho_s T) (J_u < 0) so the log axis of the paper applies");
  return res;
}

}  // namespace cgcm::figures
