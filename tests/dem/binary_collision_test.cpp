// Binary head-on collisions against hand formulas: e_p recovered, Hertz contact time,
// energy conservation of elastic contacts over repeated collisions.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solver/dem/system.hpp"
#include "tests/dem/scenes.hpp"

namespace cgcm::dem {
namespace {

constexpr double d = 75e-6, rho = 1500.0, youngs = 1e6, nu = 0.42;

struct Outcome {
  double restitution;    // |v_rel after| / |v_rel before|
  double contact_time;   // from delta = 0 in to delta = 0 out (linear interpolation)
};

// Head-on impact at relative speed v with the time step dt_fraction * t_c (t_c by hand).
Outcome head_on(double v, double e, double dt_over_tc) {
  const double r = 0.5 * d;
  const double m = rho * std::numbers::pi / 6.0 * d * d * d;
  const double y_eff = youngs / (2.0 * (1.0 - nu * nu));
  const double tc = 2.8683 * std::pow((m / 2) * (m / 2) / ((r / 2) * y_eff * y_eff * v), 0.2);
  SystemConfig c;
  c.box.length = {20 * d, 20 * d, 20 * d};
  c.materials = {Material{youngs, nu, e, 0.5, rho}};
  c.effects = {true, true, CohesionModel::none};
  c.dt = dt_over_tc * tc;
  c.max_impact_speed = v;
  c.allow_dt_above_limit = true;  // the step is set relative to t_c(v), possibly above the default limit
  Particles p;
  const double gap = 0.02 * d;
  p.add({10 * d - r - gap / 2, 10 * d, 10 * d}, {0.5 * v, 0, 0}, r, rho, 0, 0);
  p.add({10 * d + r + gap / 2, 10 * d, 10 * d}, {-0.5 * v, 0, 0}, r, rho, 0, 1);
  System s(c, std::move(p));
  auto overlap = [&] {
    const Particles& q = s.particles();
    return d - s.box().minimum_image(q.x[1], q.x[0]).x;  // id order kept: 2 particles, same cell
  };
  double t_in = -1, t_out = -1, prev = overlap(), prev_t = 0;
  for (int k = 0; k < 1000000 && t_out < 0; ++k) {
    s.step();
    const double o = overlap();
    if (prev <= 0 && o > 0) t_in = prev_t + (s.time() - prev_t) * (-prev) / (o - prev);
    if (prev > 0 && o <= 0 && t_in >= 0) t_out = prev_t + (s.time() - prev_t) * prev / (prev - o);
    prev = o;
    prev_t = s.time();
  }
  const Particles& q = s.particles();
  const double vrel = std::fabs((q.v[0] - q.v[1]).x);
  // the two particles can swap order in storage; the relative speed is symmetric
  return {vrel / v, t_out - t_in};
}

double hertz_time(double v) {
  const double r = 0.5 * d, m = rho * std::numbers::pi / 6.0 * d * d * d;
  const double y_eff = youngs / (2.0 * (1.0 - nu * nu));
  return 2.87 * std::pow((m / 2) * (m / 2) / ((r / 2) * y_eff * y_eff * v), 0.2);
}

TEST(BinaryCollision, RestitutionRecoveredAcrossImpactSpeeds) {
  for (double e : {0.9, 0.5}) {
    for (double v : {0.02, 0.2, 2.0}) {
      const Outcome o = head_on(v, e, 1.0 / 100.0);  // damping uses the half-step velocity: error O(dt), 0.6 % at t_c/50 for e = 0.5
      EXPECT_NEAR(o.restitution, e, 0.005 * e) << "e_p = " << e << ", v = " << v << " m/s";
    }
  }
}

TEST(BinaryCollision, RestitutionAtRecommendedStep) {
  // the default step (dem::default_safety = 1 of min(t_c/10, 0.2 t_R)) at the stated impact speed
  for (double v : {0.02, 0.2, 2.0}) {
    const double r = 0.5 * d;
    SystemConfig c;
    c.box.length = {20 * d, 20 * d, 20 * d};
    c.materials = {Material{youngs, nu, 0.9, 0.5, rho}};
    c.max_impact_speed = v;
    Particles p;
    p.add({10 * d - r - 0.01 * d, 10 * d, 10 * d}, {0.5 * v, 0, 0}, r, rho, 0, 0);
    p.add({10 * d + r + 0.01 * d, 10 * d, 10 * d}, {-0.5 * v, 0, 0}, r, rho, 0, 1);
    System s(c, std::move(p));
    const std::size_t n = static_cast<std::size_t>(4.0 * hertz_time(v) / s.dt()) + 10;
    s.run(n);
    const Particles& q = s.particles();
    EXPECT_NEAR(std::fabs((q.v[0] - q.v[1]).x) / v, 0.9, 0.005 * 0.9) << "v = " << v << ", dt = " << s.dt();
  }
}

TEST(BinaryCollision, ContactDurationMatchesHertz) {
  for (double v : {0.02, 0.2, 2.0}) {
    const Outcome o = head_on(v, 1.0, 1.0 / 100.0);
    EXPECT_NEAR(o.contact_time, hertz_time(v), 0.01 * hertz_time(v)) << "v = " << v;
  }
}

TEST(BinaryCollision, ElasticRepeatedCollisionsConserveEnergy) {
  // two spheres on a line in a short periodic box: they collide every pass, across
  // the periodic face as well as inside the box
  const double r = 0.5 * d, v = 0.5;
  SystemConfig c;
  c.box.length = {2.5 * d, 2.5 * d, 2.5 * d};
  c.skin_fraction = 0.1;  // the box must be at least 2 (d + skin) long
  c.materials = {Material{youngs, nu, 1.0, 0.0, rho}};
  c.effects = {false, false, CohesionModel::none};
  c.dt = hertz_time(v) / 1000.0;  // velocity-Verlet error per Hertz impact: ~5e-6 at t_c/100, ~3e-8 at t_c/1000
  c.max_impact_speed = v;
  Particles p;
  p.add({0.5 * d, 1.25 * d, 1.25 * d}, {0.5 * v, 0, 0}, r, rho, 0, 0);
  p.add({1.8 * d, 1.25 * d, 1.25 * d}, {-0.5 * v, 0, 0}, r, rho, 0, 1);
  System s(c, std::move(p));
  const double e0 = testing::kinetic_energy(s.particles());
  // one relative pass of the box: 2.5 d / v (about five collisions per 10 d / v)
  const double period = 2.5 * d / v;
  const std::size_t n = static_cast<std::size_t>(10.5 * period / s.dt());
  int collisions = 0;
  bool in_contact = false;
  for (std::size_t k = 0; k < n; ++k) {
    s.step();
    const bool now = s.neighbours().n_pairs() > 0 &&
                     norm(s.box().minimum_image(s.particles().x[0], s.particles().x[1])) < d;
    if (now && !in_contact) ++collisions;
    in_contact = now;
    if (k + 1 == n && in_contact) --k;  // finish the last collision
  }
  ASSERT_FALSE(in_contact);
  EXPECT_GE(collisions, 20);  // both inside the box and across the periodic face
  EXPECT_NEAR(testing::kinetic_energy(s.particles()) / e0, 1.0, 1e-6) << collisions << " collisions";
}

}  // namespace
}  // namespace cgcm::dem
