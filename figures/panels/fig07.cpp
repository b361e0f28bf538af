// Figure 7: scaled shear viscosity vs phi for every non-cohesive run. (a) high-T bins
// (T > 2 T_mu(phi), T_mu: mu_s,g = mu_s,c) as mu_s/(rho_s d sqrt T), eq. (3.10) dashed; (b)
// low-T bins (T < T_mu/2) as mu_s/(rho_s T sqrt(d/g)), eq. (3.12) dashed. Source:
// shear_viscosity.csv (mu_s ratio estimate). The Chialvo & Sundaresan (2013) dotted line of
// (a) is not drawn (not in closures/).
#include <fmt/format.h>

#include "closures/non_cohesive.hpp"
#include "figures/panels/figures.hpp"
#include "figures/panels/helpers.hpp"

namespace cgcm::figures {

FigureResult figure_07(const Context& ctx) {
  FigureResult res;
  const auto value = [](const CsvTable& t, std::size_t i) {
    return std::pair{at(t, i, "mu_s"), at(t, i, "mu_s_se")};
  };
  const std::string why = "alpha_0 and alpha_mus_g are one- or two-figure fits; bins within a factor 2 of the model "
                          "crossover are left out";
  VsPhiSpec a;
  a.id = "fig07a";
  a.title = "Fig. 7(a): scaled shear viscosity vs phi, high-T regime";
  a.ylabel = "mu_s / (rho_s d sqrt(T))";
  a.yname = "mu_s_over_rho_s_d_sqrtT";
  a.file = "shear_viscosity.csv";
  a.value = value;
  a.scale = [](double, double T, const RunEntry& r) { return r.c.rho_p * r.c.d * std::sqrt(T); };
  a.model = [](double f, const closures::Parameters& p) {
    return closures::shear_viscosity_collisional(f, 1.0, p) / (p.rho_s * p.d);
  };
  a.keep = [](double f, double T, const closures::Parameters& p) { return T > regime_margin * crossover_T_mu(f, p); };
  a.keep_text = "high-T bins, T > 2 T_mu(phi) where mu_s,g(T_mu) = mu_s,c(T_mu) (Table 2)";
  a.model_label = "eq. (3.10)";
  a.check_name = "mu_s_c_eq3.10";
  a.claim = "high-T shear viscosity collapses onto eq. (3.10)";
  a.why = why;
  a.tol = 0.25;
  vs_phi_panel(ctx, non_cohesive(), a, res);

  VsPhiSpec b = a;
  b.id = "fig07b";
  b.title = "Fig. 7(b): scaled shear viscosity vs phi, low-T regime";
  b.ylabel = "mu_s / (rho_s T sqrt(d/g))";
  b.yname = "mu_s_over_rho_s_T_sqrt_d_over_g";
  b.scale = [](double, double T, const RunEntry& r) { return r.c.rho_p * T * std::sqrt(r.c.d / r.c.g); };
  b.model = [](double f, const closures::Parameters& p) {
    return closures::shear_viscosity_gravitational(f, 1.0, p) / (p.rho_s * std::sqrt(p.d / p.g));
  };
  b.keep = [](double f, double T, const closures::Parameters& p) { return T < crossover_T_mu(f, p) / regime_margin; };
  b.keep_text = "low-T bins, T < T_mu(phi)/2";
  b.model_label = "eq. (3.12)";
  b.check_name = "mu_s_g_eq3.12";
  b.claim = "low-T shear viscosity collapses onto eq. (3.12) for all Fr_p";
  vs_phi_panel(ctx, non_cohesive(), b, res);
  res.notes.push_back("fig07a: the Chialvo & Sundaresan (2013) dotted line is not drawn (not in closures/)");
  return res;
}

}  // namespace cgcm::figures
