#include "reproduce/accuracy/capture.hpp"

#include <cmath>
#include <stdexcept>

#include "solver/physics/modified_cohesion.hpp"
#include "solver/physics/van_der_waals.hpp"

namespace cgcm::accuracy {

double work_of_adhesion_real(double hamaker) {
  const double r = 0.5 * diameter, s_max = 0.5 * r;
  return physics::vdw_force(hamaker, s_min_real, r, r) * s_min_real +
         physics::vdw_work(hamaker, s_min_real, s_max, r, r);
}

double energy_balance_capture_speed(double hamaker, double e) {
  return std::sqrt(2.0 * (1.0 - e * e) * work_of_adhesion_real(hamaker) / (e * e * 0.5 * particle_mass()));
}

double capture_dt_speed(const CaptureSpec& spec) {
  return energy_balance_capture_speed(spec.cohesion.hamaker, spec.restitution);
}

CaptureResult capture_speed(const CaptureSpec& spec) {
  if (spec.cohesion.model == cgcm::dem::CohesionModel::none || !(spec.cohesion.hamaker > 0))
    throw std::invalid_argument("capture_speed: needs a cohesion model and A > 0");
  CaptureResult out;
  const double v0 = capture_dt_speed(spec);
  const auto captured = [&](double v) {
    ImpactSpec s;
    s.youngs = spec.youngs;
    s.restitution = spec.restitution;
    s.speed = v;
    s.k = spec.k;
    s.dt_speed = v0;
    s.cohesion = spec.cohesion;
    const ImpactResult r = head_on_impact(s);
    out.wall_s += r.wall_s;
    ++out.impacts;
    return r.captured;
  };
  double lo = 0.5 * v0, hi = 2.0 * v0;
  for (int i = 0; i < 12 && !captured(lo); ++i) {
    hi = lo;
    lo *= 0.5;
  }
  for (int i = 0; i < 12 && captured(hi); ++i) {
    lo = hi;
    hi *= 2.0;
  }
  while (hi / lo > 1.0 + spec.relative_tol) {
    const double mid = std::sqrt(lo * hi);
    (captured(mid) ? lo : hi) = mid;
  }
  out.lower = lo;
  out.upper = hi;
  out.speed = std::sqrt(lo * hi);
  out.wall_per_impact_s = out.wall_s / out.impacts;
  return out;
}

CohesiveAtStep cohesive_at_step(double youngs, double hamaker, double dt, const std::vector<double>& speeds,
                                int n_phase) {
  CaptureSpec spec;
  spec.youngs = youngs;
  spec.restitution = 0.9;
  spec.cohesion = {dem::CohesionModel::modified, hamaker};
  const double v0 = capture_dt_speed(spec);
  spec.k = pair_contact_time(youngs, v0) / dt;
  CohesiveAtStep out{spec.k, capture_speed(spec), {}};
  for (double v : speeds) {
    ImpactSpec s;
    s.youngs = youngs;
    s.restitution = spec.restitution;
    s.speed = v;
    s.k = spec.k;
    s.dt_speed = v0;
    s.cohesion = spec.cohesion;
    double e = 0.0;
    for (int j = 0; j < n_phase; ++j) {
      s.phase = static_cast<double>(j) / n_phase;
      e += head_on_impact(s).restitution / n_phase;
    }
    out.e_coh.push_back(e);
  }
  return out;
}

}  // namespace cgcm::accuracy
