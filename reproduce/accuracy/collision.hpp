#pragma once
// Head-on binary collisions of two equal spheres (d = 75 um, rho_s = 1500, nu = 0.42,
// Table 1), non-cohesive or cohesive (eq. 2.8 plain / eq. 2.10 modified), run with the
// DEM engine at dt = t_c / k, t_c the Hertz contact time at a stated speed.
#include <string>

#include "solver/dem/system.hpp"

namespace cgcm::accuracy {

inline constexpr double diameter = 75e-6;   // d [m]
inline constexpr double density = 1500.0;   // rho_s [kg/m^3]
inline constexpr double poisson = 0.42;     // nu
inline constexpr double young_real = 7e10;  // Y^R [Pa]
inline constexpr double s_min_real = 1e-9;  // s_min^R [m]

// m of one sphere and m* = m/2 of an equal pair
[[nodiscard]] double particle_mass();
// Hertz contact time of two equal spheres at relative normal speed v (time_step.hpp).
[[nodiscard]] double pair_contact_time(double youngs, double v);

// The step of the engine's automatic rule for these particles: safety * min(t_c/10, 0.2 t_R)
// at max_impact_speed (dem::time_step_limit), as a scene without [time_step] gets it.
[[nodiscard]] double automatic_step(double youngs, double safety, double max_impact_speed = 1.0);

struct CohesionSetup {
  cgcm::dem::CohesionModel model = cgcm::dem::CohesionModel::none;
  double hamaker = 0.0;  // A^R [J]
};

// Parameters of eq. (2.10) for Y^S (eqs. 2.11-2.12 solved by physics::solve_modified_cohesion).
// Throws physics::ModifiedCohesionError when (2.11)-(2.12) have no solution.
[[nodiscard]] cgcm::dem::ModifiedVdw::Params modified_params(double young_soft, double hamaker);

struct ImpactSpec {
  double youngs = 1e6;       // Y [Pa]
  double restitution = 0.9;  // e_p
  double speed = 0.2;        // relative impact speed v [m/s] (cohesive: at the gap s_max)
  double k = 50.0;           // dt = t_c(dt_speed) / k
  double dt_speed = 0.0;     // speed for t_c in dt (0: speed)
  CohesionSetup cohesion;
  bool allow_dt_above_limit = true;        // false: let the engine's time-step rule refuse a large dt
  double phase = 0.0;        // initial gap += phase * v dt: where in a step the contact begins
};

struct ImpactResult {
  double restitution = 0.0;   // separation speed / impact speed (0: captured)
  bool captured = false;
  double contact_time = 0.0;  // first contact duration [s] (overlap > 0)
  double t_c = 0.0;           // Hertz contact time at `speed` [s]
  double dt = 0.0;            // [s]
  double wall_s = 0.0;        // wall time of the run [s]
  double steps = 0.0;
};

// Non-cohesive: start 0.02 d apart, stop once the pair separates after contact.
// Cohesive: start at the gap s_max = (r_i + r_k)/4 (range edge) and stop when the pair is
// back beyond s_max moving apart (rebound) or turns back towards each other after the
// first contact (captured: with a conservative attraction and dissipative contact, a pair
// whose separation speed vanishes inside the range cannot escape).
// Throws std::invalid_argument (from the engine) when allow_dt_above_limit is false and dt exceeds the
// engine's stability limit; std::runtime_error when the run diverges.
[[nodiscard]] ImpactResult head_on_impact(const ImpactSpec& spec);

}  // namespace cgcm::accuracy
