// Hard cases: heavy initial overlap, dense packing near phi = 0.6, cohesive clusters at
// Bo* = 3840, non-finite state detection, time-step guard.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "solver/dem/system.hpp"
#include "tests/dem/scenes.hpp"

namespace cgcm::dem {
namespace {

constexpr double d = 75e-6, rho = 1500.0;

// FCC lattice at volume fraction phi, each site displaced uniformly by up to +-jitter d.
Particles jittered_fcc(int cells, double phi, double jitter, PeriodicBox& box, std::uint64_t seed) {
  const double vp = std::numbers::pi / 6 * d * d * d;
  const double a = std::cbrt(4 * vp / phi);  // 4 spheres per cubic cell
  box.length = {cells * a, cells * a, cells * a};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec3 basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  Particles p;
  std::uint32_t id = 0;
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j)
      for (int k = 0; k < cells; ++k)
        for (const Vec3& b : basis) {
          const Vec3 c{(i + b.x + 0.25) * a, (j + b.y + 0.25) * a, (k + b.z + 0.25) * a};
          p.add(c + Vec3{jitter * d * u(rng), jitter * d * u(rng), jitter * d * u(rng)}, {}, 0.5 * d, rho, 0, id++);
        }
  return p;
}

double max_speed(const Particles& p) {
  double v = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) v = std::max(v, norm(p.v[i]));
  return v;
}

TEST(HardCases, HeavyInitialOverlapRelaxesWithBoundedSpeeds) {
  // rule: relax_overlaps clips every speed to v_cap (here the stated maximum impact
  // speed) until the largest overlap is below 1 % of r_i + r_j, then zeroes velocities
  PeriodicBox box;
  Particles p = jittered_fcc(5, 0.6, 0.12, box, 1);
  SystemConfig c;
  c.box = box;
  c.max_impact_speed = 1.0;
  System s(c, std::move(p));
  ASSERT_GT(s.max_overlap_fraction(), 0.15) << "the start must contain heavy overlaps";
  const std::size_t steps = s.relax_overlaps(1.0, 20000, 0.01);
  EXPECT_LT(steps, 20000u);
  EXPECT_LT(s.max_overlap_fraction(), 0.01);
  EXPECT_EQ(max_speed(s.particles()), 0.0);
  // then a gas-like state at phi = 0.6: runs, stays finite, overlaps stay moderate
  Particles& q = s.particles();
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 0.1);
  for (std::size_t i = 0; i < q.n_owned; ++i) q.v[i] = {g(rng), g(rng), g(rng)};
  s.refresh_forces();
  double worst_overlap = 0, worst_speed = 0;
  for (int k = 0; k < 2000; ++k) {
    s.step();
    if (k % 50 == 0) {
      worst_overlap = std::max(worst_overlap, s.max_overlap_fraction());
      worst_speed = std::max(worst_speed, max_speed(s.particles()));
    }
  }
  EXPECT_LT(worst_overlap, 0.05);
  EXPECT_LT(worst_speed, 1.0);
}

TEST(HardCases, HeavyOverlapWithoutRelaxationStaysBounded) {
  // a single pair released at 20 % overlap: the stored elastic energy (2/5) k delta^{5/2}
  // bounds the rebound speed; check it by hand
  const double r = 0.5 * d, delta = 0.2 * d;
  SystemConfig c;
  c.box.length = {20 * d, 20 * d, 20 * d};
  c.max_impact_speed = 3.0;
  Particles p;
  p.add({10 * d - r + delta / 2, 10 * d, 10 * d}, {}, r, rho, 0, 0);
  p.add({10 * d + r - delta / 2, 10 * d, 10 * d}, {}, r, rho, 0, 1);
  const double m = p.mass[0];
  System s(c, std::move(p));
  const double y_eff = 1e6 / (2 * (1 - 0.42 * 0.42));
  const double energy = 0.4 * (4.0 / 3.0) * y_eff * std::sqrt(0.5 * r) * std::pow(delta, 2.5);
  const double v_bound = std::sqrt(2 * energy / (0.5 * m));  // relative speed, no damping
  s.run(2000);
  const Particles& q = s.particles();
  const double v_rel = norm(q.v[0] - q.v[1]);
  EXPECT_GT(v_rel, 0.5 * v_bound);
  EXPECT_LT(v_rel, v_bound);
}

TEST(HardCases, CohesiveClustersAtBondNumber3840) {
  // A^R = 4e-18 J (Bo* = 3840 with g = 9.81), modified model, a slow gas at phi = 0.3
  // (rms speed 0.02 m/s, about twice the capture speed ~8 mm/s for e = 0.9)
  PeriodicBox box;
  Particles p = testing::granular_gas(10, d, 0.3, rho, 0.02, 9, box);
  SystemConfig c;
  c.box = box;
  c.effects = {true, true, CohesionModel::modified};
  c.modified_vdw = {4e-18, std::pow(1e6 / 7e10, 0.4), 1e-9, 1.641e-7, 1.548e-7};
  c.max_impact_speed = 0.5;
  System s(c, std::move(p));
  const double v0 = max_speed(s.particles());
  double worst_speed = 0;
  for (int k = 0; k < 5000; ++k) {
    s.step();
    if (k % 100 == 0) worst_speed = std::max(worst_speed, max_speed(s.particles()));
  }
  std::vector<PairForce> pairs;
  s.step_and_record(pairs);
  std::size_t contacts = 0;
  for (const PairForce& pf : pairs) contacts += pf.in_contact ? 1 : 0;
  // clusters: far more contacts than the ~1e-2 per particle of a dilute gas
  EXPECT_GT(static_cast<double>(contacts), 0.3 * static_cast<double>(s.particles().n_owned));
  EXPECT_LT(s.max_overlap_fraction(), 0.02);
  EXPECT_LT(worst_speed, 2.0 * v0);
}

TEST(HardCases, NonFiniteStateNamesTheParticle) {
  PeriodicBox box;
  Particles p = testing::granular_gas(4, d, 0.1, rho, 0.1, 2, box);
  SystemConfig c;
  c.box = box;
  System s(c, std::move(p));
  Particles& q = s.particles();
  q.v[7].y = std::nan("");
  const std::uint32_t bad = q.id[7];
  try {
    s.step();
    FAIL() << "no error for a NaN velocity";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("particle id " + std::to_string(bad)), std::string::npos) << e.what();
  }
}

TEST(HardCases, TimeStepAboveTheLimitIsRejected) {
  PeriodicBox box;
  Particles p = testing::granular_gas(4, d, 0.1, rho, 0.1, 2, box);
  SystemConfig c;
  c.box = box;
  c.max_impact_speed = 1.0;
  const TimeStepLimit lim = time_step_limit(MaterialTable(c.materials), 0.5 * d, 1.0);
  c.dt = 1.5 * lim.limit;
  try {
    System s(c, p);
    FAIL() << "dt above the limit accepted";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("exceeds the stability limit"), std::string::npos) << msg;
  }
  c.allow_dt_above_limit = true;
  EXPECT_NO_THROW(System(c, p));
  c.allow_dt_above_limit = false;
  c.dt = 0.9 * lim.limit;
  EXPECT_NO_THROW(System(c, p));
}

}  // namespace
}  // namespace cgcm::dem
