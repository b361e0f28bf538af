// Periodic box: neighbour list against brute force, exact momentum conservation, and a
// contact that crosses a periodic face keeping its tangential history.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>

#include "solver/dem/system.hpp"
#include "tests/dem/scenes.hpp"

namespace cgcm::dem {
namespace {

constexpr double d = 75e-6, rho = 1500.0;

TEST(NeighbourList, MatchesBruteForceWithGhosts) {
  // polydisperse, two materials, cohesion on (range 1.25 (r_i + r_j))
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PeriodicBox box;
  box.length = {12 * d, 9 * d, 10 * d};
  Particles p;
  for (std::uint32_t k = 0; k < 400; ++k)
    p.add({u(rng) * box.length.x, u(rng) * box.length.y, u(rng) * box.length.z}, {}, (0.3 + 0.2 * u(rng)) * d,
          rho, k % 2, 1000 + 7 * k);
  SystemConfig c;
  c.box = box;
  c.materials = {Material{}, Material{2e6, 0.3, 0.8, 0.3, 2500}};
  c.effects = {true, true, CohesionModel::plain};
  c.max_impact_speed = 0.5;
  System s(c, p);
  const Particles& q = s.particles();
  std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
  const auto& first = s.neighbours().first();
  const auto& partner = s.neighbours().partner();
  for (std::size_t i = 0; i < q.n_owned; ++i)
    for (std::uint32_t k = first[i]; k < first[i + 1]; ++k) {
      const std::uint32_t a = q.id[i], b = q.id[partner[k]];
      ASSERT_NE(a, b);
      const bool inserted = listed.insert({std::min(a, b), std::max(a, b)}).second;
      ASSERT_TRUE(inserted) << "pair " << a << "-" << b << " listed twice";
    }
  std::size_t needed = 0;
  for (std::size_t i = 0; i < q.n_owned; ++i)
    for (std::size_t j = i + 1; j < q.n_owned; ++j) {
      const double dist = norm(box.minimum_image(q.x[i], q.x[j]));
      if (dist < 1.25 * (q.radius[i] + q.radius[j])) {
        ++needed;
        EXPECT_TRUE(listed.count({std::min(q.id[i], q.id[j]), std::max(q.id[i], q.id[j])}))
            << "missing pair " << q.id[i] << "-" << q.id[j] << " at " << dist / d << " d";
      }
    }
  EXPECT_GT(needed, 50u);
  EXPECT_GT(q.n_ghost(), 0u);
}

TEST(Periodic, MomentumConservedToRoundOff) {
  for (CohesionModel coh : {CohesionModel::none, CohesionModel::modified}) {
    PeriodicBox box;
    Particles p = testing::granular_gas(10, d, 0.3, rho, 0.3, 11, box);
    for (std::size_t i = 0; i < p.n_owned; ++i) p.v[i] += Vec3{0.1, -0.05, 0.02};
    SystemConfig c;
    c.box = box;
    c.effects = {true, true, coh};
    c.modified_vdw = {4e-18, std::pow(1e6 / 7e10, 0.4), 1e-9, 1.641e-7, 1.548e-7};
    c.max_impact_speed = 1.0;
    System s(c, std::move(p));
    const Vec3 p0 = testing::momentum(s.particles());
    s.run(600);
    const Vec3 p1 = testing::momentum(s.particles());
    const double scale = s.particles().mass[0] * 0.3 * static_cast<double>(s.particles().n_owned);
    EXPECT_GT(s.rebuilds(), 2u);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(p1[k], p0[k], 1e-13 * scale) << "component " << k;
  }
}

TEST(Periodic, PolydisperseTwoMaterialGasConservesMomentum) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PeriodicBox box;
  Particles p = testing::granular_gas(9, d, 0.25, rho, 0.3, 4, box);
  Particles q;  // same centres, radii 0.35-0.5 d, every third particle a second material
  for (std::size_t i = 0; i < p.n_owned; ++i)
    q.add(p.x[i], p.v[i], (0.35 + 0.15 * u(rng)) * d, i % 3 == 0 ? 2500.0 : rho, i % 3 == 0 ? 1u : 0u, p.id[i]);
  SystemConfig c;
  c.box = box;
  c.materials = {Material{}, Material{5e6, 0.3, 0.7, 0.3, 2500}};
  c.effects = {true, true, CohesionModel::plain};
  c.max_impact_speed = 1.0;
  System s(c, std::move(q));
  const Vec3 p0 = testing::momentum(s.particles());
  const double e0 = testing::kinetic_energy(s.particles());
  s.run(800);
  const Vec3 p1 = testing::momentum(s.particles());
  const double scale = s.particles().mass[0] * 0.3 * static_cast<double>(s.particles().n_owned);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(p1[k], p0[k], 1e-13 * scale) << "component " << k;
  EXPECT_LT(testing::kinetic_energy(s.particles()), e0);  // dissipative collisions happened
}

TEST(ExternalForces, HookAndGravityAddExactImpulse) {
  // a gas with collisions: pair forces cancel, so the total momentum changes by exactly
  // (sum of external forces + total weight) x time
  PeriodicBox box;
  Particles p = testing::granular_gas(8, d, 0.3, rho, 0.2, 8, box);
  SystemConfig c;
  c.box = box;
  c.gravity = {0.0, 0.0, -9.81};
  c.max_impact_speed = 1.0;
  System s(c, std::move(p));
  Particles& q = s.particles();
  const Vec3 f_ext{2e-9, -1e-9, 0.5e-9};
  double m_total = 0.0;
  for (std::size_t i = 0; i < q.n_owned; ++i) m_total += q.mass[i];
  const Vec3 p0 = testing::momentum(q);
  const std::size_t steps = 300;
  for (std::size_t k = 0; k < steps; ++k) {
    // refilled every step by id order independence: the same force on every particle
    for (std::size_t i = 0; i < q.n_owned; ++i) q.external_force[i] = f_ext;
    if (k == 0) s.refresh_forces();
    s.step();
  }
  const Vec3 dp = testing::momentum(q) - p0;
  const double t = static_cast<double>(steps) * s.dt();
  const double n = static_cast<double>(q.n_owned);
  const Vec3 want{n * f_ext.x * t, n * f_ext.y * t, (n * f_ext.z - m_total * 9.81) * t};
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(dp[k], want[k], 1e-9 * std::fabs(want[k])) << "component " << k;
}

// A cohesive pair held in contact, spinning and sliding, carried across the periodic x face.
struct PairState {
  Vec3 v_rel, w0, w1, hist;
  std::uint64_t rebuilds;
  double x_min, x_max;
};

PairState drifting_pair(double x_start, std::size_t steps, double drift_speed = 0.5) {
  const double r = 0.5 * d;
  SystemConfig c;
  c.box.length = {8 * d, 8 * d, 8 * d};
  c.effects = {true, true, CohesionModel::modified};
  c.modified_vdw = {4e-18, std::pow(1e6 / 7e10, 0.4), 1e-9, 1.641e-7, 1.548e-7};
  c.max_impact_speed = 0.5;
  Particles p;
  const Vec3 drift{drift_speed, 0.0, 0.0};
  p.add({x_start, 4 * d, 4 * d - r + 1e-8}, drift + Vec3{0, 0.002, 0}, r, rho, 0, 5, {30, 0, 0});
  p.add({x_start, 4 * d, 4 * d + r - 1e-8}, drift + Vec3{0, -0.002, 0}, r, rho, 0, 9, {0, 0, -20});
  System s(c, std::move(p));
  PairState out{};
  out.x_min = 1e9;
  out.x_max = -1e9;
  for (std::size_t k = 0; k < steps; ++k) {
    s.step();
    const Particles& q = s.particles();
    out.x_min = std::min(out.x_min, c.box.wrap(q.x[0]).x);
    out.x_max = std::max(out.x_max, c.box.wrap(q.x[0]).x);
  }
  const Particles& q = s.particles();
  const std::size_t a = q.id[0] == 5 ? 0 : 1, b = 1 - a;
  out.v_rel = q.v[a] - q.v[b];
  out.w0 = q.omega[a];
  out.w1 = q.omega[b];
  out.hist = s.history().find(q, s.neighbours(), 5, 9);
  out.rebuilds = s.rebuilds();
  return out;
}

TEST(Periodic, ContactCrossingAFaceKeepsItsHistory) {
  const std::size_t steps = 400;  // 0.5 m/s drift: about 3 d in 400 steps
  const PairState inside = drifting_pair(2.0 * d, steps);    // stays inside the box
  const PairState crossing = drifting_pair(6.5 * d, steps);  // crosses x = L
  EXPECT_LT(crossing.x_min, 1.0 * d);
  EXPECT_GT(crossing.x_max, 7.0 * d);
  EXPECT_GT(inside.x_min, 1.5 * d);
  EXPECT_LT(inside.x_max, 6.5 * d);
  EXPECT_GT(crossing.rebuilds, 3u);
  // Galilean invariance: the same pair at rest never rebuilds its list; a history lost
  // or mis-oriented at a rebuild (or at the wrap) would show up against it
  const PairState at_rest = drifting_pair(4.0 * d, steps, 0.0);
  EXPECT_EQ(at_rest.rebuilds, 1u);
  ASSERT_GT(norm(inside.hist), 0.0) << "the pair should be in a loaded sticking contact";
  const auto close = [](const Vec3& a, const Vec3& b) { return norm(a - b) <= 1e-7 * (norm(a) + 1e-30); };
  EXPECT_TRUE(close(crossing.hist, inside.hist)) << norm(crossing.hist - inside.hist) / norm(inside.hist);
  EXPECT_TRUE(close(crossing.v_rel, inside.v_rel)) << norm(crossing.v_rel - inside.v_rel) / norm(inside.v_rel);
  EXPECT_TRUE(close(crossing.w0, inside.w0));
  EXPECT_TRUE(close(crossing.w1, inside.w1));
  EXPECT_TRUE(close(inside.hist, at_rest.hist)) << norm(inside.hist - at_rest.hist) / norm(at_rest.hist);
  EXPECT_TRUE(close(inside.v_rel, at_rest.v_rel));
  EXPECT_TRUE(close(inside.w0, at_rest.w0));
}

}  // namespace
}  // namespace cgcm::dem
