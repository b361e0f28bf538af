#pragma once
// Analytic references of cgcm-ode-checks (README.md sections 1 and 6): the closures are exact
// power laws in T on each branch, so cooling has closed-form solutions branch by branch.
#include <cmath>

#include "closures/cohesive.hpp"
#include "closures/parameters.hpp"
#include "reproduce/ode/homogeneous_cooling.hpp"

namespace cgcm::ode_checks {

using closures::Parameters;

// Power-law coefficients taken from the closures at T = 1 (the closures are exact power
// laws in T on each branch): J_c = KJ T^1.5, J_g = cJ T^2, mu_s,g = cmu T, mu_s,c = Kmu T^.5.
struct Coeffs {
  double KJ, cJ, cmu, Kmu;
  Coeffs(const Parameters& p, double phi, double e)
      : KJ(closures::dissipation_J0(phi, 1.0, e, p)),
        cJ(closures::dissipation_gravitational(phi, 1.0, e, p)),
        cmu(closures::shear_viscosity_gravitational(phi, 1.0, p)),
        Kmu(closures::shear_viscosity_collisional(phi, 1.0, p)) {}
};

// Non-cohesive cooling: Haff until T* = (a/b)^2, then T ~ 1/t.
struct CoolingRef {
  double a, b, T0, Ts, ts;
  CoolingRef(const Parameters& p, double phi, double T0_) : T0(T0_) {
    const Coeffs c(p, phi, closures::effective_restitution(p));
    a = c.KJ / (1.5 * p.rho_s * phi);
    b = c.cJ / (1.5 * p.rho_s * phi);
    Ts = (a / b) * (a / b);
    ts = 2.0 / a * (1.0 / std::sqrt(Ts) - 1.0 / std::sqrt(T0));
  }
  [[nodiscard]] double T(double t) const {
    if (t <= ts) return T0 / std::pow(1.0 + 0.5 * a * std::sqrt(T0) * t, 2);
    return Ts / (1.0 + b * Ts * (t - ts));
  }
};

// Cohesive cooling, eq334 at gammadot = 0 (see tests/ode/test_cooling.cpp for the derivation).
struct CohCoolingRef {
  double a1, b1, beta, c, T0, Ts, ts, Tcl, tcl;
  CohCoolingRef(const Parameters& p, double phi, double T0_) : T0(T0_) {
    const Coeffs k(p, phi, 0.0);
    a1 = k.KJ / (1.5 * p.rho_s * phi);
    b1 = k.cJ / (1.5 * p.rho_s * phi);
    const double e = closures::effective_restitution(p);
    beta = 1.0 - e * e;
    Tcl = ode::coh_clamp_temperature(p);
    c = Tcl * e * e;
    Ts = (a1 / b1) * (a1 / b1);
    const double q = std::sqrt(beta / c);
    ts = (std::atan(std::sqrt(T0) * q) - std::atan(std::sqrt(Ts) * q)) / (0.5 * a1 * std::sqrt(beta * c));
    tcl = ts + std::log(K(Ts) / K(Tcl)) / (b1 * c);
  }
  [[nodiscard]] double K(double T) const { return T / (beta * T + c); }
  [[nodiscard]] double T(double t) const {
    if (t <= ts) {
      const double q = std::sqrt(beta / c);
      const double s = std::tan(std::atan(std::sqrt(T0) * q) - 0.5 * a1 * std::sqrt(beta * c) * t) / q;
      return s * s;
    }
    if (t <= tcl) {
      const double x = K(Ts) * std::exp(-b1 * c * (t - ts));
      return c * x / (1.0 - beta * x);
    }
    return Tcl / (1.0 + b1 * Tcl * (t - tcl));
  }
};

inline const char* branch(double a, double b) { return a <= b ? "g" : "c"; }

}  // namespace cgcm::ode_checks
