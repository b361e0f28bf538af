#pragma once
// Capture speed of a cohesive head-on impact: the largest relative speed at s_max that
// ends in a bound pair, found by bisection on head_on_impact (the rebound/capture
// outcome is monotonic in the impact speed).
#include <vector>

#include "reproduce/accuracy/collision.hpp"

namespace cgcm::accuracy {

// Work of adhesion of the real plain model (Y^R, eq. 2.8) between contact and s_max,
// W_adh = F_vdw(A, s_min) s_min + int_{s_min}^{s_max} F_vdw(A, s) ds (closed form), and
// the energy-balance capture speed v_c = sqrt(2 (1 - e^2) W_adh / (e^2 m*)) (neglects the
// cohesive force inside the contact) -- the scale that brackets the bisection.
[[nodiscard]] double work_of_adhesion_real(double hamaker);
[[nodiscard]] double energy_balance_capture_speed(double hamaker, double e);

struct CaptureSpec {
  double youngs = 1e6;
  double restitution = 0.9;
  CohesionSetup cohesion;
  double k = 50.0;             // dt = t_c(v_c estimate) / k, fixed for all speeds of the search
  double relative_tol = 0.01;  // bracket width / speed at the end
};

struct CaptureResult {
  double speed = 0.0;    // geometric mean of the final bracket [m/s]
  double lower = 0.0;    // largest speed seen captured
  double upper = 0.0;    // smallest speed seen rebounding
  double wall_s = 0.0;   // total wall time of the search
  double wall_per_impact_s = 0.0;
  int impacts = 0;
};

[[nodiscard]] CaptureResult capture_speed(const CaptureSpec& spec);

// dt used by capture_speed for a spec (t_c at the energy-balance v_c of the real model).
[[nodiscard]] double capture_dt_speed(const CaptureSpec& spec);

// Head-on cohesive impacts (modified eq. 2.10, Y^S = youngs, e_p = 0.9) at a fixed step dt:
// the capture speed, and the effective restitution e_coh at each of `speeds`, the mean over
// n_phase contact-start phases (where a contact starts within a step moves e by more than
// dt does).
struct CohesiveAtStep {
  double k = 0.0;  // t_c(v_c^EB) / dt
  CaptureResult capture;
  std::vector<double> e_coh;
};
[[nodiscard]] CohesiveAtStep cohesive_at_step(double youngs, double hamaker, double dt, const std::vector<double>& speeds,
                                              int n_phase);

}  // namespace cgcm::accuracy
