#pragma once
// System 1: homogeneous cooling of a granular gas (no shear, no dilation):
//   (3/2) rho_s phi dT/dt = -D(phi, T)
// non-cohesive: D = J_coll = min(J_coll,g, J_coll,c) (eq. 3.23) with e = e_eff;
// cohesive (hamaker > 0): D = cohesive_dissipation(phi, T, 0, 0) in the selected
// CohesivePteForm (eq334 at gammadot = 0 is min(J_g, J_c)(e_coh); table2 adds the
// alpha_coh3 tau_y W(x)/x sqrt(T)/d term).
// Roots located by CVODE (and restarted across):
//   0: the min() switch, (J_g - J_c)/(J_g + J_c) = 0 (collisional -> gravitational branch);
//   1: the e_coh clamp, T = alpha_e F_coh^max d / (m_p e_eff^2) (cohesive only);
//   2: T = T_stop (ends the run; for the table2 cohesive form at gammadot = 0 the yield
//      dissipation alpha_coh3 tau_y sqrt(T)/d makes dT/dt ~ -sqrt(T): T reaches 0 in FINITE
//      time, ln T -> -inf, so an integration in ln T must stop at a floor).

#include <vector>

#include "closures/parameters.hpp"
#include "reproduce/ode/integrate.hpp"

namespace cgcm::ode {

struct CoolingOptions {
  TForm form = TForm::log_T;
  double rtol = 1e-10;
  double atol = 1e-14;  // on ln T (log_T) or on T [m^2/s^2] (constrained)
  bool locate_kinks = true;
  bool cohesive = false;  // use the cohesive dissipation (needs p.hamaker > 0 to differ)
  double T_stop = 0.0;    // stop when T falls to this [m^2/s^2] (0: never)
};

struct CoolingSample {
  double t, T;
};

struct CoolingResult {
  int flag = 0;
  bool stopped = false;  // T reached T_stop (last event)
  std::vector<CoolingSample> samples;
  std::vector<Event> events;  // with info[0] = min switch, info[1] = e_coh clamp
  SolverStats stats;
};

// dT/dt of the cooling ODE [m^2/s^3].
[[nodiscard]] double cooling_dTdt(const closures::Parameters& p, double phi, double T, bool cohesive);

// T at which e_coh reaches 0 (the clamp of eq. 3.33); 0 for hamaker = 0.
[[nodiscard]] double coh_clamp_temperature(const closures::Parameters& p);

CoolingResult integrate_cooling(const closures::Parameters& p, double phi, double T0,
                                const std::vector<double>& t_out, const CoolingOptions& opts = {});

}  // namespace cgcm::ode
