#include "solver/scene/scene_system.hpp"

#include <fmt/format.h>

#include <cmath>

#include "solver/physics/modified_cohesion.hpp"
#include "solver/scene/initial_particles.hpp"
#include "solver/scene/scene_error.hpp"

namespace cgcm::scene {

dem::SystemConfig make_system_config(const Scene& s) {
  const auto& m = s.material;
  dem::SystemConfig c;
  c.box.length = {s.domain.size[0], s.domain.size[1], s.domain.size[2]};
  c.materials = {dem::Material{m.Y_soft, m.nu, m.e_p, m.mu_p, m.rho_p}};
  c.effects.friction = s.effects.friction;
  c.effects.rotation = s.effects.rotation;
  c.effects.cohesion = s.effects.cohesion == Cohesion::off     ? dem::CohesionModel::none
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
  c.i_know = s.time_step.i_know;
  return c;
}

dem::System build_system(const Scene& s) {
  dem::Particles p = make_initial_particles(s);
  if (s.initial.kind != InitialKind::random_dense) return dem::System(make_system_config(s), std::move(p));

  // Grow the particles from the kDenseStartPhi packing to full size in steps of 0.5 % of the
  // diameter; after each step a damped DEM relaxation (velocities scaled by 0.8 every step,
  // frictionless, no gravity, no cohesion) brings the overlaps below 0.5 % of the contact distance.
  std::vector<double> target_radius(p.n_owned);
  for (std::size_t i = 0; i < p.n_owned; ++i) target_radius[p.id[i]] = p.radius[i];
  dem::SystemConfig relax_config = make_system_config(s);
  relax_config.gravity = {};
  relax_config.effects.cohesion = dem::CohesionModel::none;
  relax_config.effects.friction = false;  // frictional spheres jam near 0.55: pack frictionless
  relax_config.effects.rotation = false;
  const double tolerance = 0.005;
  const std::size_t max_steps_per_stage = 20000;
  double lambda = std::cbrt(std::min(1.0, kDenseStartPhi / s.initial.phi));
  dem::Particles relaxed = std::move(p);
  while (lambda < 1.0) {
    lambda = std::min(1.0, lambda * 1.005);
    dem::Particles grown;
    for (std::size_t i = 0; i < relaxed.n_owned; ++i)
      grown.add(relaxed.x[i], {}, target_radius[relaxed.id[i]] * lambda, s.material.rho_p, 0, relaxed.id[i]);
    dem::System sys(relax_config, std::move(grown));
    std::size_t k = 0;
    for (; k < max_steps_per_stage; ++k) {
      if (k % 10 == 0 && sys.max_overlap_fraction() < tolerance) break;
      sys.step();
      auto& q = sys.particles();
      for (std::size_t i = 0; i < q.n_owned; ++i) {
        q.v[i] *= 0.8;
        q.omega[i] *= 0.8;
      }
    }
    if (k == max_steps_per_stage)
      throw SceneError(
          fmt::format("{}: [initial] kind = \"random_dense\" at phi = {:g}: overlaps still {:.3g} of the "
                      "contact distance after {} relaxation steps at {:.1f} % of the final size",
                      s.file.string(), s.initial.phi, sys.max_overlap_fraction(), k, 100.0 * lambda));
    relaxed = sys.particles();
    relaxed.clear_ghosts();
  }
  for (std::size_t i = 0; i < relaxed.n_owned; ++i) relaxed.v[i] = relaxed.omega[i] = {};
  draw_velocities(s, relaxed, s.seed + 1);
  return dem::System(make_system_config(s), std::move(relaxed));
}

}  // namespace cgcm::scene
