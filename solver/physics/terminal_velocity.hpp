#pragma once
// Single-particle terminal settling velocity (Table 1 "terminal velocity based on
// Wen & Yu drag law"). The force balance, at eps = 1 by default, is
//     m_p g (1 - rho_g/rho_p) = |f_d(v_t)|           (buoyancy included, the default)
//     m_p g                   = |f_d(v_t)|           (Buoyancy::excluded)
// with f_d the drag part of the gas force (drag.hpp; the -V_p grad p_g part is the
// buoyancy term on the left). Solved by TOMS 748 (root_finding.hpp) on a bracket grown from the
// Stokes estimate, to relative accuracy ~1e-15, for any drag evaluator whose force
// gamma_p(v) v increases with v.

#include <functional>

#include "solver/physics/drag.hpp"
#include "solver/physics/root_finding.hpp"

namespace cgcm::physics {

struct SettlingParticle {
  double d = 0.0;      // diameter [m]
  double rho_p = 0.0;  // particle material density [kg/m^3]
  double g = 0.0;      // |gravity| [m/s^2]
  double rho_g = 0.0;  // gas density [kg/m^3]
  double mu_g = 0.0;   // gas viscosity [Pa s]
};

enum class Buoyancy { included, excluded };

// Any drag law: returns gamma_p [kg/s] with f_d = gamma_p (u_g - v_p) for the given state.
using DragCoefficientFn = std::function<double(const DragState&)>;

// Net downward force the drag must balance: m_p g (1 - rho_g/rho_p) or m_p g [N].
[[nodiscard]] double settling_weight(const SettlingParticle& p, Buoyancy b = Buoyancy::included);

// v_t [m/s] >= 0. Throws std::invalid_argument for non-positive d, rho_p, rho_g, mu_g,
// negative g, eps outside (0, 1], or a particle that does not sink (rho_p <= rho_g with
// buoyancy); RootFindingError if no bracket is found (drag not growing with speed).
[[nodiscard]] double terminal_velocity(const SettlingParticle& p, const DragCoefficientFn& drag,
                                       Buoyancy b = Buoyancy::included, double eps = 1.0);
[[nodiscard]] double terminal_velocity(const SettlingParticle& p, const DragLaw& drag = {},
                                       Buoyancy b = Buoyancy::included, double eps = 1.0);

}  // namespace cgcm::physics
