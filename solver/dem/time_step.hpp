#pragma once
// Time-step limits: the Hertz contact time at a stated maximum impact speed and the
// Rayleigh-wave time, for the smallest particles of every material pair.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "solver/dem/material.hpp"

namespace cgcm::dem {

// Duration of an elastic Hertz impact at relative normal speed v (Johnson 1987):
// t_c = 2.8683 (m*^2 / (r* Y*^2 v))^{1/5}.
[[nodiscard]] inline double hertz_contact_time(double y_eff, double r_eff, double m_eff, double v) {
  return 2.8683 * std::pow(m_eff * m_eff / (r_eff * y_eff * y_eff * v), 0.2);
}

// Rayleigh time t_R = pi r sqrt(rho/G) / (0.1631 nu + 0.8766), G = Y / (2 (1 + nu)).
[[nodiscard]] inline double rayleigh_time(double r, const Material& m) {
  const double g = m.youngs / (2.0 * (1.0 + m.poisson));
  return std::numbers::pi * r * std::sqrt(m.density / g) / (0.1631 * m.poisson + 0.8766);
}

struct TimeStepLimit {
  double hertz_time = 0.0;     // smallest t_c at the maximum impact speed
  double rayleigh_time = 0.0;  // smallest t_R
  // Largest admissible step: min(t_c / 10, 0.2 t_R) (the thresholds LIGGGHTS warns at).
  double limit = 0.0;
  // Recommended step: safety * limit.
  double recommended = 0.0;
};

inline constexpr double hertz_time_fraction = 0.1;
inline constexpr double rayleigh_time_fraction = 0.2;

// Default step = default_safety * limit, i.e. t_c/10 at max_impact_speed where the Hertz time
// binds. Chosen by measurement (reproduce/accuracy/README.md section 1): at this step binary
// impacts keep e_p = 0.9 within 0.22 % (k = 10, 0.59 % at the worst contact phase; impacts
// slower than max_impact_speed have a larger k = t_c(v)/dt), cohesive impacts their capture
// speed within the 1 % bisection and e_coh within 0.003 of t_c(v_c)/50
// (timestep_cohesive.csv), and the quick profile's figures stay within their per-point
// statistical error of those at 0.5 (pooled over five realisations, p/(rho_s T H) shifts by
// +3.4 +- 1.1 % and the low-T mu_s by +13 +- 4 %: compare_realisations.py), at 0.52-0.76x the
// CPU time (0.55x for the whole quick profile; bench/knob_cost.py).
inline constexpr double default_safety = 1.0;
// Said where a saved state's step differs from a configuration's: a run saved by a build with
// the earlier default resumes only with that build (its scene leaves the step to the rule).
inline constexpr const char* default_safety_before = "the default safety was 0.5 before 2026-12-18";

[[nodiscard]] inline TimeStepLimit time_step_limit(const MaterialTable& materials, double r_min,
                                                   double max_impact_speed, double safety = default_safety) {
  if (!(r_min > 0.0) || !(max_impact_speed > 0.0) || !(safety > 0.0 && safety <= 1.0))
    throw std::invalid_argument("time_step_limit: need r_min > 0, max_impact_speed > 0, 0 < safety <= 1");
  TimeStepLimit t;
  t.hertz_time = std::numeric_limits<double>::max();
  t.rayleigh_time = std::numeric_limits<double>::max();
  const auto& mats = materials.materials();
  for (std::uint32_t a = 0; a < mats.size(); ++a) {
    t.rayleigh_time = std::min(t.rayleigh_time, rayleigh_time(r_min, mats[a]));
    for (std::uint32_t b = 0; b < mats.size(); ++b) {
      const double vol = 4.0 / 3.0 * std::numbers::pi * r_min * r_min * r_min;
      const double ma = mats[a].density * vol, mb = mats[b].density * vol;
      t.hertz_time = std::min(t.hertz_time, hertz_contact_time(materials(a, b).y_eff, 0.5 * r_min,
                                                               ma * mb / (ma + mb), max_impact_speed));
    }
  }
  t.limit = std::min(hertz_time_fraction * t.hertz_time, rayleigh_time_fraction * t.rayleigh_time);
  t.recommended = safety * t.limit;
  return t;
}

}  // namespace cgcm::dem
