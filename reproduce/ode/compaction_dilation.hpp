#pragma once
// System 3: uniform compaction (div u_s < 0) or dilation (div u_s > 0) at an imposed,
// constant rate of dilation D = div u_s, no shear.
//   Mass:    d phi/dt = -phi D                                  (phi = phi0 exp(-D t))
//   PTE:     (3/2) rho_s phi dT/dt = -p D + mu_b D^2 - J_coll(phi, T, D)
// The energy density E = (3/2) rho_s phi T obeys dE/dt + E D = -p D + mu_b D^2 - J_coll in a
// homogeneous deformation (the conservative form with u_s = D x / 3 per axis); expanding
// dE/dt = (3/2) rho_s (phi dT/dt + T dphi/dt) and dphi/dt = -phi D, the (3/2) rho_s T dphi/dt
// term cancels E D exactly, leaving the T equation above. Writing dE/dt = RHS without the
// E D term would add a spurious +(3/2) rho_s phi T D to the T equation.
// mu_b uses alpha_mub_com for D < 0 and alpha_mub_dil for D >= 0 (Table 2): the asymmetry.
// J_coll,c = J_0 + J_u D is floored at 0 by the closures (errata #20).
// State: (ln phi, ln T) or (phi, T) with T > 0 constrained. Located roots (restart):
//   0: J_coll min() switch, 1: J_0 + J_u D = 0 (floor), 2: phi = phi_stop (ends the run).

#include <vector>

#include "closures/parameters.hpp"
#include "reproduce/ode/integrate.hpp"

namespace cgcm::ode {

struct CompactionOptions {
  TForm form = TForm::log_T;
  double rtol = 1e-10;
  double atol = 1e-14;
  bool locate_kinks = true;
  double phi_stop = 0.0;  // end the run when phi reaches this (0: never)
};

struct CompactionSample {
  double t, phi, T;
};

struct CompactionResult {
  int flag = 0;
  bool stopped = false;
  std::vector<CompactionSample> samples;
  std::vector<Event> events;
  SolverStats stats;
};

// dT/dt [m^2/s^3] at (phi, T) under D.
[[nodiscard]] double compaction_dTdt(const closures::Parameters& p, double phi, double T, double div_us);

CompactionResult integrate_compaction(const closures::Parameters& p, double phi0, double T0, double div_us,
                                      const std::vector<double>& t_out, const CompactionOptions& opts = {});

}  // namespace cgcm::ode
