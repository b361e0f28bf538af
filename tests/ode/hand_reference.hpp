#pragma once
// Hand-derived references for the ODE checks, written from the paper's formulas (Table 2,
// eqs. 3.6, 3.10, 3.15, 3.22, 3.25, 3.33) independently of closures/ and reproduce/ode/.

#include <cmath>

namespace cgcm::ode::test {

inline constexpr double kSqrtPi = 1.7724538509055160273;

struct Hand {
  double d = 75e-6, rho = 1500.0, g = 9.81, e_p = 0.9, mu_p = 0.5, phi_c = 0.61;
  [[nodiscard]] double g0(double phi) const {
    return (1.0 - phi / 2.0) / std::pow(1.0 - phi, 3) + 0.58 * phi * phi / std::pow(phi_c - phi, 1.5);
  }
  [[nodiscard]] double e_eff() const { return e_p - 1.5 * mu_p * std::exp(-3.0 * mu_p); }
  [[nodiscard]] double eta() const { return (1.0 + e_p) / 2.0; }
  // dT/dt = -a T^{3/2} on the collisional branch (per unit (1 - e^2): a1 = a / (1 - e^2)).
  [[nodiscard]] double a1(double phi) const { return 8.0 * phi * g0(phi) / (kSqrtPi * d); }
  // dT/dt = -b T^2 on the gravitational branch, per unit (1 - e^2).
  [[nodiscard]] double b1(double phi) const {
    return 2.0 / 3.0 * 45.0 * phi * g0(phi) * std::sqrt(d / g) / (d * d);
  }
  // Shear-viscosity coefficients: mu_s,c = Kmu sqrt(T), mu_s,g = cmu T.
  [[nodiscard]] double Kmu(double phi) const {
    const double G = g0(phi), et = eta();
    const double kin = 5.0 * kSqrtPi / (48.0 * G * et * (2.0 - et)) * (1.0 + 1.6 * phi * et * G) *
                       (1.0 + 1.6 * et * (3.0 * et - 2.0) * phi * G);
    return (2.0 + 1.6) / 6.0 * (kin + 3.2 * et * phi * phi * G / kSqrtPi) * rho * d;
  }
  [[nodiscard]] double cmu(double phi) const { return 8.0 * g0(phi) * phi * phi * rho * std::sqrt(d / g); }
  // Dissipation coefficients: J_c = KJ T^{3/2}, J_g = cJ T^2 (e = e_eff).
  [[nodiscard]] double KJ(double phi) const {
    const double e = e_eff();
    return 12.0 / kSqrtPi * phi * phi * g0(phi) * (1.0 - e * e) * rho / d;
  }
  [[nodiscard]] double cJ(double phi) const {
    const double e = e_eff();
    return 45.0 * phi * phi * g0(phi) * (1.0 - e * e) * rho / (d * d) * std::sqrt(d / g);
  }
  [[nodiscard]] double mass() const { return rho * M_PI * d * d * d / 6.0; }
  [[nodiscard]] double F_max(double A, double s_min = 1e-9) const { return A * d / (24.0 * s_min * s_min); }
  [[nodiscard]] double tau_y(double phi, double A) const {
    const double f = phi * (0.0249 * phi * phi * phi - 0.0215 * phi * phi + 0.0048 * phi + 0.0005);
    return f * F_max(A) / ((phi_c - phi) * d * d);
  }
};

}  // namespace cgcm::ode::test
