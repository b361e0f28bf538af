#include "reproduce/accuracy/collision.hpp"

#include <cmath>
#include <numbers>

#include "reproduce/accuracy/timer.hpp"
#include "solver/physics/modified_cohesion.hpp"

namespace cgcm::accuracy {

using namespace cgcm::dem;

double particle_mass() { return density * std::numbers::pi / 6.0 * diameter * diameter * diameter; }

double pair_contact_time(double youngs, double v) {
  const double y_eff = youngs / (2.0 * (1.0 - poisson * poisson));  // eq. (2.5a), equal materials
  return hertz_contact_time(y_eff, 0.25 * diameter, 0.5 * particle_mass(), v);
}

double automatic_step(double youngs, double safety, double max_impact_speed) {
  const MaterialTable mats(std::vector<Material>{Material{youngs, poisson, 0.9, 0.0, density}});
  return time_step_limit(mats, 0.5 * diameter, max_impact_speed, safety).recommended;
}

ModifiedVdw::Params modified_params(double young_soft, double hamaker) {
  const physics::ModifiedCohesion m =
      physics::solve_modified_cohesion({young_real, young_soft, s_min_real, 0.5 * diameter, 0.5 * diameter});
  return {hamaker, m.theta, s_min_real, m.s_min_soft, m.s_o};
}

ImpactResult head_on_impact(const ImpactSpec& spec) {
  const double r = 0.5 * diameter, v = spec.speed;
  const bool cohesive = spec.cohesion.model != CohesionModel::none;
  ImpactResult out;
  out.t_c = pair_contact_time(spec.youngs, v);
  SystemConfig c;
  c.box.length = {20 * diameter, 20 * diameter, 20 * diameter};
  c.materials = {Material{spec.youngs, poisson, spec.restitution, 0.0, density}};
  c.effects = {false, false, spec.cohesion.model};
  if (spec.cohesion.model == CohesionModel::plain) c.plain_vdw = {spec.cohesion.hamaker, s_min_real};
  if (spec.cohesion.model == CohesionModel::modified) c.modified_vdw = modified_params(spec.youngs, spec.cohesion.hamaker);
  const double dt_speed = spec.dt_speed > 0 ? spec.dt_speed : v;
  c.max_impact_speed = dt_speed;
  c.dt = pair_contact_time(spec.youngs, dt_speed) / spec.k;
  c.allow_dt_above_limit = spec.allow_dt_above_limit;
  const double s_max = 0.5 * r;  // (r_i + r_k)/4
  const double gap0 = (cohesive ? 0.9998 * s_max : 0.02 * diameter) + spec.phase * v * c.dt;
  const double mid = 10 * diameter;
  Particles p;
  p.add({mid - r - 0.5 * gap0, mid, mid}, {0.5 * v, 0, 0}, r, density, 0, 0);
  p.add({mid + r + 0.5 * gap0, mid, mid}, {-0.5 * v, 0, 0}, r, density, 0, 1);
  System s(c, std::move(p));  // throws std::invalid_argument for dt above the limit without allow_dt_above_limit
  out.dt = s.dt();
  const Stopwatch clock;
  // separation x_1 - x_0 (both ids), relative normal speed (positive = separating)
  const auto state = [&](double& sep, double& vn) {
    const Particles& q = s.particles();
    const std::size_t a = q.id[0] == 0 ? 0 : 1, b = 1 - a;
    const Vec3 dx = s.box().minimum_image(q.x[b], q.x[a]);
    sep = norm(dx);
    vn = dot(q.v[b] - q.v[a], dx) / sep;
  };
  double sep = 0, vn = 0;
  state(sep, vn);
  double prev_overlap = diameter - sep, prev_t = 0.0, t_in = -1.0, prev_vn = vn;
  bool touched = false;
  // generous cap: 50 flights across the range (or the initial gap)
  const double t_cap = 50.0 * (cohesive ? s_max : gap0 + diameter) / v + 20.0 * out.t_c;
  while (s.time() < t_cap) {
    s.step();
    state(sep, vn);
    const double overlap = diameter - sep;
    if (prev_overlap <= 0 && overlap > 0 && !touched) {
      t_in = prev_t + (s.time() - prev_t) * (-prev_overlap) / (overlap - prev_overlap);
      touched = true;
    }
    if (prev_overlap > 0 && overlap <= 0 && touched && out.contact_time == 0.0)
      out.contact_time = prev_t + (s.time() - prev_t) * prev_overlap / (prev_overlap - overlap) - t_in;
    if (touched && prev_vn > 0 && vn <= 0) {  // turned back after contact: captured
      out.captured = true;
      break;
    }
    const bool outside = cohesive ? sep - diameter > 1.001 * s_max : overlap < 0;
    if (touched && outside && vn > 0 && (cohesive || out.contact_time > 0)) {
      out.restitution = vn / v;
      break;
    }
    prev_overlap = overlap;
    prev_t = s.time();
    prev_vn = vn;
  }
  if (!out.captured && out.restitution == 0.0) out.captured = true;  // still bound at the cap
  out.wall_s = clock.seconds();
  out.steps = static_cast<double>(s.steps());
  return out;
}

}  // namespace cgcm::accuracy
