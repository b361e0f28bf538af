#pragma once
// Table 2, cohesive particles (van der Waals, Geldart Group A): pressure, yield stress,
// fluidity-corrected shear stress, cohesive restitution and the PTE balance (§3.2).
// Parameters::hamaker = A^R = 0 reduces every function here to its non-cohesive twin.

#include <cmath>
#include <limits>

#include "closures/lambert_w.hpp"
#include "closures/non_cohesive.hpp"

namespace cgcm::closures {

// F_coh^max = A^R d / (24 s_min^R^2), eq. (3.25) (errata #1: the square).
[[nodiscard]] inline double cohesive_force_max(const Parameters& p) noexcept {
  return p.hamaker * p.d / (24.0 * p.s_min * p.s_min);
}

// Cohesive pressure, eq. (3.28): rho_s H(phi) T - alpha_coh1 F/d^2 phi^2
//   (+ alpha_coh2 F/d^2 (phi - phi_a)^2 / (phi_c - phi) for phi >= phi_a).
// Negative (net attraction) at low T and phi < ~0.4 by design of the model.
[[nodiscard]] inline double cohesive_pressure(double phi, double T, const Parameters& p) noexcept {
  const double f = regularised_phi(phi, p);
  const double scale = cohesive_force_max(p) / (p.d * p.d);
  double pc = pressure(f, T, p) - p.alpha_coh1 * scale * f * f;
  if (f >= p.phi_a) pc += p.alpha_coh2 * scale * (f - p.phi_a) * (f - p.phi_a) / (p.phi_c - f);
  return pc;
}

// f_phi(phi) = phi (0.0249 phi^3 - 0.0215 phi^2 + 0.0048 phi + 0.0005), eq. (3.31).
[[nodiscard]] inline double yield_stress_factor(double phi, const Parameters& p) noexcept {
  const double f = regularised_phi(phi, p);
  return f * (((p.f_phi_c3 * f + p.f_phi_c2) * f + p.f_phi_c1) * f + p.f_phi_c0);
}

// tau_y = f_phi(phi) F_coh^max / ((phi_c - phi) d^2), eq. (3.31) (errata #3).
[[nodiscard]] inline double yield_stress(double phi, const Parameters& p) noexcept {
  const double f = regularised_phi(phi, p);
  return yield_stress_factor(f, p) * cohesive_force_max(p) / ((p.phi_c - f) * p.d * p.d);
}

// Fluidity argument x = alpha_w rho_s T / tau_y (§3.2.2); +inf when tau_y = 0.
[[nodiscard]] inline double fluidity_argument(double phi, double T, const Parameters& p) noexcept {
  const double ty = yield_stress(phi, p);
  if (ty <= 0.0) return std::numeric_limits<double>::infinity();
  return p.alpha_w * p.rho_s * regularised_T(T) / ty;
}

// Yield-stress part of the shear stress, tau_y W(x)/x (eq. 3.29): tau_y at T = 0, decaying
// like tau_y ln(x)/x as agitation grows (x -> inf); 0 when tau_y = 0.
[[nodiscard]] inline double cohesive_excess_shear_stress(double phi, double T, const Parameters& p) {
  const double ty = yield_stress(phi, p);
  if (ty <= 0.0) return 0.0;
  return ty * lambert_w0_over_x(p.alpha_w * p.rho_s * regularised_T(T) / ty);
}

// Shear stress of the cohesive model, mu_s^* gammadot + tau_y W(x)/x (eq. 3.29; errata #8).
// Finite as gammadot -> 0, where it is the agitation-weakened yield stress.
[[nodiscard]] inline double cohesive_shear_stress(double phi, double T, double gamma_dot, const Parameters& p) {
  return shear_viscosity(phi, T, p) * std::abs(gamma_dot) + cohesive_excess_shear_stress(phi, T, p);
}

// mu_s^coh = mu_s^* + (tau_y / gammadot) W(x)/x, eq. (3.32). Singular at gammadot = 0 with
// a yield stress: returns +inf there (use cohesive_shear_stress in a momentum equation).
[[nodiscard]] inline double cohesive_shear_viscosity(double phi, double T, double gamma_dot, const Parameters& p) {
  const double excess = cohesive_excess_shear_stress(phi, T, p);
  const double gd = std::abs(gamma_dot);
  if (excess == 0.0) return shear_viscosity(phi, T, p);
  if (gd == 0.0) return std::numeric_limits<double>::infinity();
  return shear_viscosity(phi, T, p) + excess / gd;
}

// e_coh = sqrt(e_eff^2 - alpha_e F_coh^max d / (m_p T)), eq. (3.33) (errata #6):
// 0 where the radicand is negative (capture) and at T = 0 with cohesion.
[[nodiscard]] inline double cohesive_restitution(double T, const Parameters& p) noexcept {
  const double e = effective_restitution(p);
  const double F = cohesive_force_max(p);
  if (F <= 0.0) return e;
  const double Tr = regularised_T(T);
  if (Tr <= 0.0) return 0.0;
  const double r = e * e - p.alpha_e * F * p.d / (particle_mass(p) * Tr);
  return r > 0.0 ? std::sqrt(r) : 0.0;
}

// Right-hand side D of the cohesive PTE balance "-sigma:grad u_s = D", in the form chosen
// by p.cohesive_pte_form (errata #5):
//   table2: D = min(J_g, J_c)(e_coh) + alpha_coh3 tau_y W(x)/x sqrt(T)/d
//   eq334 : D = min(J_g, J_c)(e_coh) + gammadot tau_y W(x)/x   (3.34 with the yield work moved right)
[[nodiscard]] inline double cohesive_dissipation_given_excess(double phi, double T, double div_us, double gamma_dot,
                                                              double excess_shear_stress, const Parameters& p) noexcept {
  const double collisions = dissipation(phi, T, div_us, cohesive_restitution(T, p), p);
  if (p.cohesive_pte_form == CohesivePteForm::eq334) return collisions + std::abs(gamma_dot) * excess_shear_stress;
  return collisions + p.alpha_coh3 * excess_shear_stress * std::sqrt(regularised_T(T)) / p.d;
}
[[nodiscard]] inline double cohesive_dissipation(double phi, double T, double div_us, double gamma_dot,
                                                 const Parameters& p) {
  return cohesive_dissipation_given_excess(phi, T, div_us, gamma_dot, cohesive_excess_shear_stress(phi, T, p), p);
}

// -sigma:grad u_s of the cohesive closure stress in a homogeneous state:
//   -p_coh div_us + mu_b div_us^2 + (mu_s^* gammadot + tau_y W(x)/x) |gammadot|
[[nodiscard]] inline double cohesive_production(double phi, double T, double div_us, double gamma_dot,
                                                const Parameters& p) {
  return -cohesive_pressure(phi, T, p) * div_us + bulk_viscosity(phi, T, div_us, p) * div_us * div_us +
         cohesive_shear_stress(phi, T, gamma_dot, p) * std::abs(gamma_dot);
}

// Net PTE source of the cohesive closures in a homogeneous state, production - D, formed
// without subtracting the yield-stress work gammadot tau_y W(x)/x from itself: in the eq334
// form it sits in both cohesive_production and cohesive_dissipation, and at low T their
// difference loses every digit. Use this (not the difference) in T equations:
//   table2: -p_coh div + mu_b div^2 + (mu_s^* gammadot + tau_y W/x) gammadot - J(e_coh) - alpha_coh3 tau_y W/x sqrt(T)/d
//   eq334 : -p_coh div + mu_b div^2 + mu_s^* gammadot^2 - J(e_coh)
[[nodiscard]] inline double cohesive_pte_net_source(double phi, double T, double div_us, double gamma_dot,
                                                    const Parameters& p) {
  const double gd = std::abs(gamma_dot);
  const double common = -cohesive_pressure(phi, T, p) * div_us + bulk_viscosity(phi, T, div_us, p) * div_us * div_us +
                        shear_viscosity(phi, T, p) * gd * gd -
                        dissipation(phi, T, div_us, cohesive_restitution(T, p), p);
  if (p.cohesive_pte_form == CohesivePteForm::eq334) return common;
  const double excess = cohesive_excess_shear_stress(phi, T, p);
  return common + excess * (gd - p.alpha_coh3 * std::sqrt(regularised_T(T)) / p.d);
}

}  // namespace cgcm::closures
