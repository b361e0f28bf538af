#pragma once
// System 4: 0-D two-fluid suspension. A homogeneous, periodic suspension of particles (volume
// fraction phi, velocity v) in gas (eps = 1 - phi, velocity u), vertical axis up, gravity -g.
// The mean pressure gradient of a periodic domain carries the mixture weight,
//   -dp/dz = G = (phi rho_p + eps rho_g) g,
// so the mixture momentum phi rho_p v + eps rho_g u is conserved, and
//   phi rho_p dv/dt = beta (u - v) + phi G - phi rho_p g = beta w - phi eps (rho_p - rho_g) g
//   eps rho_g du/dt = -beta (u - v) + eps G - eps rho_g g = -beta w + phi eps (rho_p - rho_g) g
// with slip w = u - v and beta(eps, |w|) the two-fluid exchange coefficient of the solver's
// drag law (solver/physics/drag.hpp, DragLaw::beta: Wen & Yu or Beetstra).
// Steady slip: beta(w) w = phi eps (rho_p - rho_g) g, i.e. per particle f_d = eps V_p (rho_p -
// rho_g) g; at phi -> 0 this is the single-particle terminal velocity with buoyancy (Table 1
// v_t). Near it the slip relaxes as exp(-t/tau) with
//   1/tau = (d(beta w)/dw) (1/(eps rho_g) + 1/(phi rho_p))  ->  (d f_d/dw)/m_p  (phi -> 0),
// which is 1/tau_p^St = 18 mu_g/(rho_p d^2) in the Stokes limit (Re -> 0).

#include <vector>

#include "closures/parameters.hpp"
#include "reproduce/ode/sundials.hpp"
#include "solver/physics/drag.hpp"

namespace cgcm::ode {

struct TwoFluidParams {
  double phi = 1e-6;
  double d = 75e-6, rho_p = 1500.0, rho_g = 1.3, mu_g = 1.8e-5, g = 9.81;
  physics::DragLaw drag{};
  // From the closure parameters (d, rho_s, rho_g, mu_g, g) and a volume fraction.
  static TwoFluidParams from(const closures::Parameters& p, double phi, physics::DragModel m = physics::DragModel::wen_yu);
};

// beta [kg/(m^3 s)] at slip speed |w|.
[[nodiscard]] double two_fluid_beta(const TwoFluidParams& tp, double slip);
// dv/dt, du/dt.
void two_fluid_rhs(const TwoFluidParams& tp, double v, double u, double& dv, double& du);

struct TwoFluidSample {
  double t, v, u, slip;
};

struct TwoFluidResult {
  int flag = 0;
  std::vector<TwoFluidSample> samples;
  SolverStats stats;
};

// From rest (v = u = 0), or from (v0, u0).
TwoFluidResult integrate_two_fluid(const TwoFluidParams& tp, const std::vector<double>& t_out, double rtol = 1e-10,
                                   double atol = 1e-14, double v0 = 0.0, double u0 = 0.0);

// Steady slip by KINSOL on ln(beta(w) w / (phi eps (rho_p - rho_g) g)) = 0 in ln w.
KinsolResult two_fluid_steady_slip(const TwoFluidParams& tp);

// Linear relaxation time of the slip at slip w (difference quotient of beta w).
[[nodiscard]] double two_fluid_relaxation_time(const TwoFluidParams& tp, double w);

}  // namespace cgcm::ode
