#pragma once
// Ingredients shared by every closure of Table 2: the radial distribution function at
// contact, the restitution factors, and the edge rules for phi and T.
// All functions are inline and allocation-free: cheap enough per cell per time step.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "closures/parameters.hpp"

namespace cgcm::closures {

inline constexpr double sqrt_pi = 1.7724538509055160273;  // sqrt(pi)

// Edge rule for phi (errata #21): phi is clamped to [0, phi_c - jamming_margin].
// phi < 0 (undershoot in a two-fluid code) reads as 0; phi >= phi_c reads as the cap.
// The checked entry point evaluate() instead throws under JammingRule::reject.
[[nodiscard]] inline double regularised_phi(double phi, const Parameters& p) noexcept {
  return std::clamp(phi, 0.0, p.phi_c - p.jamming_margin);
}

// Edge rule for T: T < 0 is unphysical and reads as 0 (every closure is then at its
// T -> 0 limit, which is finite).
[[nodiscard]] inline double regularised_T(double T) noexcept { return T > 0.0 ? T : 0.0; }

// g0, eq. (3.6) (Chialvo & Sundaresan 2013):
//   g0 = (1 - phi/2)/(1 - phi)^3 + alpha_g0 phi^2 / (phi_c - phi)^{3/2}
[[nodiscard]] inline double radial_distribution(double phi, const Parameters& p) noexcept {
  const double f = regularised_phi(phi, p);
  const double one_m = 1.0 - f;
  const double gap = p.phi_c - f;
  return (1.0 - 0.5 * f) / (one_m * one_m * one_m) + p.alpha_g0 * f * f / (gap * std::sqrt(gap));
}

// eta = (1 + e_p)/2, Table 2.
[[nodiscard]] inline double eta(const Parameters& p) noexcept { return 0.5 * (1.0 + p.e_p); }

// e_eff = e_p - (3/2) mu_p exp(-3 mu_p), eq. (3.16) (errata #7: mu is mu_p).
[[nodiscard]] inline double effective_restitution(const Parameters& p) noexcept {
  return p.e_p - 1.5 * p.mu_p * std::exp(-3.0 * p.mu_p);
}

// H(phi) = phi (1 + 4 eta phi g0), eq. (3.5); p = rho_s H T.
[[nodiscard]] inline double pressure_factor(double phi, const Parameters& p) noexcept {
  const double f = regularised_phi(phi, p);
  return f * (1.0 + 4.0 * eta(p) * f * radial_distribution(f, p));
}

// Particle mass m_p = rho_s pi d^3 / 6 (errata #6: the m of eq. 3.33).
[[nodiscard]] inline double particle_mass(const Parameters& p) noexcept {
  return p.rho_s * std::numbers::pi * p.d * p.d * p.d / 6.0;
}

}  // namespace cgcm::closures
