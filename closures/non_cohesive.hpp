#pragma once
// Table 2, non-cohesive particles: pressure, bulk and shear viscosity and the collisional
// dissipation of pseudo-thermal energy (Gu et al. 2019, §3.1).
// Arguments: phi [-], T [m^2/s^2], div_us [1/s]; parameters carry d, rho_s, g, e_p, mu_p.
// Edge rules: phi and T are regularised as in kinetic_theory.hpp, so every function is
// finite for any finite input; T = 0 gives 0 for every quantity here.

#include <algorithm>
#include <cmath>

#include "closures/kinetic_theory.hpp"

namespace cgcm::closures {

// p = rho_s phi [1 + 4 eta phi g0] T, eqs. (3.4)-(3.5).
[[nodiscard]] inline double pressure(double phi, double T, const Parameters& p) noexcept {
  return p.rho_s * pressure_factor(phi, p) * regularised_T(T);
}

// mu_b = alpha_mub eta 8/(3 sqrt(pi)) phi^2 g0 rho_s d sqrt(T), eq. (3.8);
// alpha_mub = alpha_mub_com for div_us < 0 (compaction), alpha_mub_dil for div_us >= 0.
[[nodiscard]] inline double bulk_viscosity(double phi, double T, double div_us, const Parameters& p) noexcept {
  const double f = regularised_phi(phi, p);
  const double alpha = div_us < 0.0 ? p.alpha_mub_com : p.alpha_mub_dil;
  return alpha * eta(p) * 8.0 / (3.0 * sqrt_pi) * f * f * radial_distribution(f, p) * p.rho_s * p.d *
         std::sqrt(regularised_T(T));
}

// High-T (collisional) shear viscosity, eq. (3.10):
//   mu_s,c = (2 + alpha_0)/6 [5 sqrt(pi)/(48 g0 eta (2 - eta)) (1 + 8/5 phi eta g0)
//            (1 + 8/5 eta (3 eta - 2) phi g0) + 16/5 eta phi^2 g0 / sqrt(pi)] rho_s d sqrt(T)
// The first (kinetic) term stays finite as phi -> 0: g0 -> 1.
[[nodiscard]] inline double shear_viscosity_collisional(double phi, double T, const Parameters& p) noexcept {
  const double f = regularised_phi(phi, p);
  const double g0 = radial_distribution(f, p);
  const double et = eta(p);
  const double kinetic = 5.0 * sqrt_pi / (48.0 * g0 * et * (2.0 - et)) * (1.0 + 1.6 * f * et * g0) *
                         (1.0 + 1.6 * et * (3.0 * et - 2.0) * f * g0);
  const double collisional = 3.2 * et * f * f * g0 / sqrt_pi;
  return (2.0 + p.alpha_0) / 6.0 * (kinetic + collisional) * p.rho_s * p.d * std::sqrt(regularised_T(T));
}

// Low-T (gravitational) shear viscosity, eqs. (3.11)-(3.12):
//   mu_s,g = alpha_mus_g g0 phi^2 rho_s T sqrt(d/g)
// g = 0 makes the gravitational regime vanish: mu_s,g = +inf, so min() picks mu_s,c.
[[nodiscard]] inline double shear_viscosity_gravitational(double phi, double T, const Parameters& p) noexcept {
  const double f = regularised_phi(phi, p);
  const double Tr = regularised_T(T);
  if (p.g <= 0.0) return Tr > 0.0 && f > 0.0 ? HUGE_VAL : 0.0;
  return p.alpha_mus_g * radial_distribution(f, p) * f * f * p.rho_s * Tr * std::sqrt(p.d / p.g);
}

// mu_s = min(mu_s,g, mu_s,c), eq. (3.13). This is mu_s^* of the cohesive model.
[[nodiscard]] inline double shear_viscosity(double phi, double T, const Parameters& p) noexcept {
  return std::min(shear_viscosity_gravitational(phi, T, p), shear_viscosity_collisional(phi, T, p));
}

// J_0 = 12/sqrt(pi) phi^2 g0 (1 - e^2) rho_s T^{3/2} / d, eq. (3.15), with e = e_eff by
// default; the cohesive model passes e = e_coh (eq. 3.34).
[[nodiscard]] inline double dissipation_J0(double phi, double T, double e, const Parameters& p) noexcept {
  const double f = regularised_phi(phi, p);
  const double Tr = regularised_T(T);
  return 12.0 / sqrt_pi * f * f * radial_distribution(f, p) * (1.0 - e * e) * p.rho_s * Tr * std::sqrt(Tr) / p.d;
}

// J_u = -3 alpha_Ju (1 - e^2) phi^2 rho_s g0 T, eq. (3.19).
[[nodiscard]] inline double dissipation_Ju(double phi, double T, double e, const Parameters& p) noexcept {
  const double f = regularised_phi(phi, p);
  return -3.0 * p.alpha_Ju * (1.0 - e * e) * f * f * p.rho_s * radial_distribution(f, p) * regularised_T(T);
}

// J_coll,c = J_0 + J_u div_us, eq. (3.24). J_u < 0 makes it negative for
// div_us > (4/(sqrt(pi) alpha_Ju)) sqrt(T)/d ~ 0.645 sqrt(T)/d; it is floored at 0
// (a dissipation rate cannot be a source; errata #20).
[[nodiscard]] inline double dissipation_collisional(double phi, double T, double div_us, double e,
                                                   const Parameters& p) noexcept {
  return std::max(0.0, dissipation_J0(phi, T, e, p) + dissipation_Ju(phi, T, e, p) * div_us);
}

// J_coll,g = alpha_Jg phi^2 g0 (1 - e^2) rho_s T^2 / d^2 sqrt(d/g), eqs. (3.21)-(3.22).
// g = 0: +inf (no gravitational regime), as for mu_s,g.
[[nodiscard]] inline double dissipation_gravitational(double phi, double T, double e, const Parameters& p) noexcept {
  const double f = regularised_phi(phi, p);
  const double Tr = regularised_T(T);
  if (p.g <= 0.0) return Tr > 0.0 && f > 0.0 && e * e < 1.0 ? HUGE_VAL : 0.0;
  return p.alpha_Jg * f * f * radial_distribution(f, p) * (1.0 - e * e) * p.rho_s * Tr * Tr / (p.d * p.d) *
         std::sqrt(p.d / p.g);
}

// J_coll = min(J_coll,g, J_coll,c), eq. (3.23).
[[nodiscard]] inline double dissipation(double phi, double T, double div_us, double e, const Parameters& p) noexcept {
  return std::min(dissipation_gravitational(phi, T, e, p), dissipation_collisional(phi, T, div_us, e, p));
}
[[nodiscard]] inline double dissipation(double phi, double T, double div_us, const Parameters& p) noexcept {
  return dissipation(phi, T, div_us, effective_restitution(p), p);
}

// Rate of production of PTE by the closure stress in a homogeneous state, errata #23:
//   -sigma : grad u_s = -p div_us + mu_b div_us^2 + mu_s gammadot^2   (2 S:S = gammadot^2)
[[nodiscard]] inline double production(double phi, double T, double div_us, double gamma_dot,
                                       const Parameters& p) noexcept {
  return -pressure(phi, T, p) * div_us + bulk_viscosity(phi, T, div_us, p) * div_us * div_us +
         shear_viscosity(phi, T, p) * gamma_dot * gamma_dot;
}

}  // namespace cgcm::closures
