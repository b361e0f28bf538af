#pragma once
// Reference curves the figures draw: the kinetic theory of Lun, Savage, Jeffrey &
// Chepurniy (1984) for smooth inelastic spheres, written here in Lun et al.'s own form
// (independently of non_cohesive.hpp, so a test can check eq. (3.10) with alpha_0 = 1
// recovers it). g0 is the same eq. (3.6) the paper uses throughout.

#include <cmath>
#include <numbers>

#include "closures/kinetic_theory.hpp"

namespace cgcm::closures::lun1984 {

// p = rho_s phi (1 + 2 (1 + e) phi g0) T
[[nodiscard]] inline double pressure(double phi, double T, const Parameters& p) noexcept {
  const double f = regularised_phi(phi, p);
  return p.rho_s * f * (1.0 + 2.0 * (1.0 + p.e_p) * f * radial_distribution(f, p)) * regularised_T(T);
}

// mu_b = (8/(3 sqrt(pi))) eta phi^2 g0 rho_s d sqrt(T), eq. (3.7)
[[nodiscard]] inline double bulk_viscosity(double phi, double T, const Parameters& p) noexcept {
  const double f = regularised_phi(phi, p);
  return 8.0 / (3.0 * sqrt_pi) * eta(p) * f * f * radial_distribution(f, p) * p.rho_s * p.d *
         std::sqrt(regularised_T(T));
}

// mu = (5 sqrt(pi)/96) rho_s d sqrt(T) [ (1 + 8/5 eta phi g0)(1 + 8/5 eta (3 eta - 2) phi g0)
//        / (eta (2 - eta) g0) + 768/(25 pi) eta phi^2 g0 ]
[[nodiscard]] inline double shear_viscosity(double phi, double T, const Parameters& p) noexcept {
  const double f = regularised_phi(phi, p);
  const double g0 = radial_distribution(f, p);
  const double et = eta(p);
  const double bracket = (1.0 + 1.6 * et * f * g0) * (1.0 + 1.6 * et * (3.0 * et - 2.0) * f * g0) /
                             (et * (2.0 - et) * g0) +
                         768.0 / (25.0 * std::numbers::pi) * et * f * f * g0;
  return 5.0 * sqrt_pi / 96.0 * p.rho_s * p.d * std::sqrt(regularised_T(T)) * bracket;
}

}  // namespace cgcm::closures::lun1984
