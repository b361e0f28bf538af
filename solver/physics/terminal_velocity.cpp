#include "solver/physics/terminal_velocity.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "solver/physics/root_finding.hpp"

namespace cgcm::physics {

double settling_weight(const SettlingParticle& p, Buoyancy b) {
  const double m_p = p.rho_p * std::numbers::pi * p.d * p.d * p.d / 6.0;
  const double factor = (b == Buoyancy::included) ? 1.0 - p.rho_g / p.rho_p : 1.0;
  return m_p * p.g * factor;
}

double terminal_velocity(const SettlingParticle& p, const DragCoefficientFn& drag, Buoyancy b, double eps) {
  if (!(p.d > 0.0) || !(p.rho_p > 0.0) || !(p.rho_g > 0.0) || !(p.mu_g > 0.0) || !(p.g >= 0.0)) {
    throw std::invalid_argument("terminal_velocity: need d, rho_p, rho_g, mu_g > 0 and g >= 0");
  }
  if (!(eps > 0.0 && eps <= 1.0)) throw std::invalid_argument("terminal_velocity: eps must be in (0, 1]");
  if (b == Buoyancy::included && !(p.rho_p > p.rho_g)) {
    throw std::invalid_argument("terminal_velocity: rho_p <= rho_g, the particle does not settle");
  }
  const double weight = settling_weight(p, b);
  if (weight == 0.0) return 0.0;
  auto residual = [&](double v) {
    const DragState s{p.d, eps, v, p.rho_g, p.mu_g};
    return drag(s) * v - weight;
  };
  // Bracket: residual(0) = -weight < 0; grow from the Stokes velocity until positive.
  const double v_stokes = weight / (3.0 * std::numbers::pi * p.mu_g * p.d);
  double hi = v_stokes;
  int grow = 0;
  while (!(residual(hi) > 0.0)) {
    hi *= 4.0;
    if (++grow > 200 || !std::isfinite(hi)) {
      throw RootFindingError("terminal_velocity: drag never balances the weight (no bracket)");
    }
  }
  double lo = 0.0;
  // Tighten the lower end where possible so the root finder starts on a narrow bracket.
  double trial = hi;
  for (int k = 0; k < 200; ++k) {
    trial *= 0.5;
    if (residual(trial) < 0.0) {
      lo = trial;
      break;
    }
    hi = trial;
  }
  return bracketed_root(residual, lo, hi, RootTolerance{0.0, 2.0 * 2.220446049250313e-16, 200},
                    "terminal_velocity");
}

double terminal_velocity(const SettlingParticle& p, const DragLaw& drag, Buoyancy b, double eps) {
  return terminal_velocity(p, DragCoefficientFn([&drag](const DragState& s) { return drag.coefficient(s); }),
                           b, eps);
}

}  // namespace cgcm::physics
