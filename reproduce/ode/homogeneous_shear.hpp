#pragma once
// System 2: homogeneous simple shear at rate gammadot (div u_s = 0):
//   (3/2) rho_s phi dT/dt = P(phi, T, gammadot) - D(phi, T, gammadot)
// non_cohesive: P = production = mu_s gammadot^2,          D = dissipation = J_coll (eq. 3.14);
// cohesive:     P = cohesive_production = (mu_s* gammadot + tau_y W(x)/x) gammadot,
//               D = cohesive_dissipation in the CohesivePteForm of the Parameters
//               (table2: J_coll(e_coh) + alpha_coh3 tau_y W(x)/x sqrt(T)/d; eq334: J_coll(e_coh)
//                + gammadot tau_y W(x)/x, i.e. eq. 3.34).
// eq334 cancellation: cohesive_production contains +gammadot tau_y W(x)/x and the eq334
// cohesive_dissipation adds the same term back, so P - D formed from those two functions loses
// all digits at low T, where tau_y W/x gammadot >> mu_s gammadot^2 ~ J (the relative rounding
// is eps tau_y / (mu_s gammadot)). Here P and D are therefore the non-cancelling parts:
//   eq334: P = production(phi, T, 0, gammadot) = mu_s* gammadot^2 (eq. 3.34's PTE source),
//          D = dissipation(phi, T, 0, e_coh(T)),
// algebraically identical to cohesive_production - cohesive_dissipation.
// The steady states are the roots of the algebraic balance P = D, solved by KINSOL as
// F(u) = ln(P/D) = 0 in u = ln T (P, D > 0 for T > 0, gammadot > 0; on a power-law branch
// F is linear in u, so Newton converges in one step there).

#include <vector>

#include "closures/parameters.hpp"
#include "reproduce/ode/integrate.hpp"

namespace cgcm::ode {

enum class ShearModel { non_cohesive, cohesive };

[[nodiscard]] double shear_production(const closures::Parameters& p, double phi, double T, double gd, ShearModel m);
[[nodiscard]] double shear_dissipation(const closures::Parameters& p, double phi, double T, double gd, ShearModel m);
[[nodiscard]] double shear_dTdt(const closures::Parameters& p, double phi, double T, double gd, ShearModel m);
// The rheology: shear stress sigma_xy [Pa] and particle pressure [Pa] at (phi, T, gammadot).
[[nodiscard]] double shear_stress(const closures::Parameters& p, double phi, double T, double gd, ShearModel m);
[[nodiscard]] double particle_pressure(const closures::Parameters& p, double phi, double T, ShearModel m);
// ln(P/D): the KINSOL residual, as a function of T.
[[nodiscard]] double balance_residual(const closures::Parameters& p, double phi, double T, double gd, ShearModel m);

struct SteadyOptions {
  TForm form = TForm::log_T;
  double rtol = 1e-10;
  double atol = 1e-14;
  double newton_distance_tol = 1e-11;  // stop when |f/f'| in ln T is below this
  double t_max = 1e15;                 // [s] (relaxation ~ 1/gammadot^2 as gammadot -> 0)
  bool locate_kinks = true;            // root-find the min() switches of mu_s and J_coll
};

struct SteadyState {
  int flag = 0;          // CVODE flag of the last advance; < 0 failure
  bool converged = false;
  double T = 0.0;
  double t = 0.0;        // time at which the steady-state criterion was met
  long n_kinks = 0;      // located min() switches / clamps crossed
  SolverStats stats;
};

// Integrate from T0 until steady.
SteadyState steady_by_cvode(const closures::Parameters& p, double phi, double gd, ShearModel m, double T0,
                            const SteadyOptions& opts = {});

struct BalanceRoot {
  double T = 0.0;
  bool stable = false;  // d(P - D)/dT < 0
  int kinsol_flag = 0;
  double fnorm = 0.0;
  SolverStats stats;
};

// KINSOL from T_guess (u = ln T).
BalanceRoot steady_by_kinsol(const closures::Parameters& p, double phi, double gd, ShearModel m, double T_guess);

// Every root of the balance in [T_lo, T_hi]: scan ln(P/D) on a log grid (n_per_decade points
// per decade) for sign changes, polish each bracket with KINSOL from its log-midpoint
// (bisection fallback if KINSOL leaves the bracket), classify stability.
std::vector<BalanceRoot> balance_roots(const closures::Parameters& p, double phi, double gd, ShearModel m,
                                       double T_lo, double T_hi, int n_per_decade = 40);

}  // namespace cgcm::ode
