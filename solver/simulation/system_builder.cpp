#include "solver/simulation/system_builder.hpp"

#include <fmt/format.h>

#include <cmath>

#include "solver/dem/hertz_mindlin.hpp"
#include "solver/dem/shear.hpp"
#include "solver/physics/modified_cohesion.hpp"
#include "solver/simulation/initial_particles.hpp"
#include "solver/scene/scene_error.hpp"

namespace cgcm::simulation {

using scene::Cohesion;
using scene::InitialKind;
using scene::TimeStepRule;
using scene::Scene;
using scene::SceneError;

dem::SystemConfig make_system_config(const Scene& s) {
  const auto& m = s.material;
  dem::SystemConfig c;
  c.box.length = {s.domain.size[0], s.domain.size[1], s.domain.size[2]};
  c.box.shear_rate = s.shear.rate;
  c.box.shear_controlled = s.shear.controlled();
  c.materials = {dem::Material{m.Y_soft, m.nu, m.e_p, m.mu_p, m.rho_p}};
  c.effects.friction = s.effects.friction;
  c.effects.rotation = s.effects.rotation;
  c.effects.cohesion = s.effects.cohesion == Cohesion::none    ? dem::CohesionModel::none
                       : s.effects.cohesion == Cohesion::plain ? dem::CohesionModel::plain
                                                               : dem::CohesionModel::modified;
  // eq. (2.8) with the real Hamaker constant and s_min^R on the soft particles.
  c.plain_vdw = {m.A_real, m.s_min_real};
  if (s.effects.cohesion == Cohesion::modified) {
    const double r = 0.5 * m.d;
    const auto mc = physics::solve_modified_cohesion({m.Y_real, m.Y_soft, m.s_min_real, r, r});
    c.modified_vdw = {m.A_real, mc.theta, m.s_min_real, mc.s_min_soft, mc.s_o};
  }
  if (s.effects.gravity) c.gravity = {s.gravity[0], s.gravity[1], s.gravity[2]};
  c.dt = s.time_step.rule == TimeStepRule::explicit_dt ? s.time_step.dt : 0.0;
  c.max_impact_speed = s.time_step.max_impact_speed;
  c.safety = s.time_step.safety;
  c.allow_dt_above_limit = s.time_step.allow_dt_above_limit;
  c.skin_fraction = s.neighbour.skin;
  return c;
}

dem::Particles relax_overlaps(const Scene& s, dem::Particles p, std::size_t max_steps, const std::string& what) {
  dem::SystemConfig config = make_system_config(s);
  config.gravity = {};
  config.effects.cohesion = dem::CohesionModel::none;
  config.effects.friction = false;  // frictional spheres jam near 0.55: pack frictionless
  config.effects.rotation = false;
  config.box.shear_rate = 0.0;  // packed at rest; a sheared scene gets its profile afterwards
  config.box.shear_controlled = false;
  for (std::size_t i = 0; i < p.n_owned; ++i) p.v[i] = p.omega[i] = {};  // from rest
  dem::System sys(config, std::move(p));
  // FIRE (Bitzek et al., Phys. Rev. Lett. 97, 170201, 2006) at the DEM's fixed dt: the
  // velocities are turned towards the forces while the power F.v is positive and zeroed when
  // it turns negative. Near jamming it converges where viscous damping stalls (a velocity
  // scaled by 0.8 every step stopped 0.3 % short of phi = 0.62 after 20 000 steps).
  constexpr double kAlphaStart = 0.1, kAlphaShrink = 0.99;
  constexpr int kStepsBeforeShrink = 5;
  double alpha = kAlphaStart;
  int positive = 0;
  std::size_t k = 0;
  for (; k < max_steps; ++k) {
    if (k % 10 == 0 && sys.max_overlap_fraction() < kRelaxTolerance) break;
    sys.step();
    auto& q = sys.particles();
    double power = 0.0, vv = 0.0, ff = 0.0;
    for (std::size_t i = 0; i < q.n_owned; ++i) {
      power += cgcm::dot(q.force[i], q.v[i]);
      vv += cgcm::norm2(q.v[i]);
      ff += cgcm::norm2(q.force[i]);
    }
    if (power > 0.0 && ff > 0.0) {
      const double mix = alpha * std::sqrt(vv / ff);
      for (std::size_t i = 0; i < q.n_owned; ++i) q.v[i] = (1.0 - alpha) * q.v[i] + mix * q.force[i];
      if (++positive > kStepsBeforeShrink) alpha *= kAlphaShrink;
    } else {
      for (std::size_t i = 0; i < q.n_owned; ++i) q.v[i] = {};
      alpha = kAlphaStart;
      positive = 0;
    }
  }
  if (k == max_steps)
    throw SceneError(fmt::format("{}: overlaps still {:.3g} of the contact distance after {} relaxation steps", what,
                                 sys.max_overlap_fraction(), k));
  dem::Particles relaxed = sys.particles();
  relaxed.clear_ghosts();
  for (std::size_t i = 0; i < relaxed.n_owned; ++i) relaxed.v[i] = relaxed.omega[i] = {};
  return relaxed;
}

OverlapReport largest_overlap(const dem::System& sys) {
  OverlapReport r;
  const auto& p = sys.particles();
  const auto& first = sys.neighbours().first();
  const auto& partner = sys.neighbours().partner();
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for (std::uint32_t k = first[i]; k < first[i + 1]; ++k) {
      const std::uint32_t j = partner[k];
      const double sum = p.radius[i] + p.radius[j];
      const double delta = sum - cgcm::norm(p.x[i] - p.x[j]);
      if (delta / sum <= r.fraction) continue;
      const double r_eff = p.radius[i] * p.radius[j] / sum;
      const double m_eff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
      const double u = dem::HertzNormal::elastic_energy(sys.materials()(p.material[i], p.material[j]), delta, r_eff);
      r = {delta / sum, std::sqrt(2.0 * u / m_eff), p.id[i], p.id[j]};
    }
  return r;
}

std::string OverlapReport::describe(const Scene& s) const {
  return fmt::format(
      "particles {} and {} overlap by {:.3g} % of their contact distance; the stored Hertz energy would launch them "
      "apart at {:.3g} m/s ({:.3g} x [time_step] max_impact_speed = {:g} m/s, the speed dt resolves)",
      id_i, id_j, 100.0 * fraction, launch_speed, launch_speed / s.time_step.max_impact_speed,
      s.time_step.max_impact_speed);
}

std::string overlap_warning(const Scene& s, const dem::System& sys) {
  if (s.initial.kind != InitialKind::file || s.initial.relax) return {};
  const OverlapReport r = largest_overlap(sys);
  if (!r.heavy(s.time_step.max_impact_speed)) return {};
  return s.initial.file.string() + ": " + r.describe(s) +
         "; set [initial] relax = true to move the particles apart before the run";
}

namespace {
// A sheared scene starts with the streaming profile (and its mean spin) on top of the drawn
// velocities: the images across the sliding faces then move with their neighbours.
dem::System sheared_start(const Scene& s, dem::Particles p) {
  dem::SystemConfig c = make_system_config(s);
  if (s.shear.rate != 0.0) dem::add_streaming_profile(p, c.box, s.effects.rotation);
  return dem::System(std::move(c), std::move(p));
}
}  // namespace

dem::System build_system(const Scene& s) {
  dem::Particles p = make_initial_particles(s);
  if (s.initial.kind == InitialKind::file && s.initial.relax) {
    dem::Particles relaxed = relax_overlaps(s, p, 200000, s.initial.file.string() + ": [initial] relax = true");
    for (std::size_t i = 0; i < relaxed.n_owned; ++i) relaxed.v[i] = p.v[relaxed.id[i]];  // the file's velocities
    return sheared_start(s, std::move(relaxed));
  }
  if (s.initial.kind != InitialKind::random_dense) return sheared_start(s, std::move(p));

  // Grow the particles from the kDenseStartPhi packing to full size in steps of 0.5 % of the
  // diameter, relaxing the overlaps after each step.
  std::vector<double> target_radius(p.n_owned);
  for (std::size_t i = 0; i < p.n_owned; ++i) target_radius[p.id[i]] = p.radius[i];
  double lambda = std::cbrt(std::min(1.0, kDenseStartPhi / s.initial.phi));
  dem::Particles relaxed = std::move(p);
  while (lambda < 1.0) {
    lambda = std::min(1.0, lambda * 1.005);
    dem::Particles grown;
    for (std::size_t i = 0; i < relaxed.n_owned; ++i)
      grown.add(relaxed.x[i], {}, target_radius[relaxed.id[i]] * lambda, s.material.rho_p, 0, relaxed.id[i]);
    relaxed = relax_overlaps(s, std::move(grown), 20000,
                             fmt::format("{}: [initial] kind = \"random_dense\" at phi = {:g}, at {:.1f} % of the "
                                         "final size",
                                         s.file.string(), s.initial.phi, 100.0 * lambda));
  }
  draw_velocities(s, relaxed, s.seed + 1);
  return sheared_start(s, std::move(relaxed));
}

}  // namespace cgcm::simulation
