// The lane kernel (accumulate_pair_forces_lanes: four pairs per evaluation, force_kernel.hpp)
// against the scalar kernel (accumulate_pair_forces_scalar), bit for bit: every component
// of every force, torque and tangential history and every history flag compared with
// EXPECT_EQ, for each law System instantiates (Hertz x NoTangential | Mindlin x NoCohesion |
// PlainVdw | ModifiedVdw) with rotation on and off, over several steps of a dense,
// polydisperse, two-material packing in a periodic box (ghosts across every face).
// Configuration: 6^3 particles on a jittered cubic lattice of spacing 2 r0, radii
// 0.97-1.03 r0, so that neighbours overlap by up to ~4 % of d or stand apart by gaps inside
// the cohesion range; random velocities, a quarter of the particles sliding fast
// (1 m/s, far above the Coulomb cap of a 1e-2 m/s contact), random spins. The kernels run
// on copies of the System's state at each of 12 steps (histories as the run leaves them,
// starting from zero), and at each step once more with histories seeded at random (any
// direction, so the rotation into the tangent plane takes the series, the 1/sqrt(1 - x)
// and the x >= 1 branches; lengths 1e-9-1e-5 m, below and far above the Coulomb cap;
// seeded on pairs out of contact too, which must be cleared).
// The forces and torques start from non-zero values, as the external and gravity terms do.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "solver/dem/effects_law.hpp"
#include "solver/dem/force_kernel.hpp"
#include "solver/dem/system.hpp"

namespace cgcm::dem {
namespace {

constexpr double r0 = 37.5e-6;
constexpr int n_side = 6;

SystemConfig config_for(bool friction, bool rotation, CohesionModel cohesion, CoulombCap cap) {
  SystemConfig c;
  c.box = PeriodicBox{{n_side * 2.0 * r0, n_side * 2.0 * r0, n_side * 2.0 * r0}};
  c.materials = {Material{1e6, 0.42, 0.9, 0.5, 1500.0}, Material{5e6, 0.3, 0.6, 0.3, 2500.0}};
  c.effects = Effects{friction, rotation, cohesion};
  c.tangential.cap = cap;
  c.plain_vdw.hamaker = 1e-18;
  c.modified_vdw.hamaker_real = 1e-18;
  c.modified_vdw.theta = 0.01;
  c.dt = 2e-7;
  c.check_finite = false;
  return c;
}

// Uniform: every particle of radius r0, material 0 (the kernel that broadcasts them).
Particles packing(std::uint64_t seed, bool uniform = false) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Particles p;
  std::uint32_t id = 0;
  for (int a = 0; a < n_side; ++a)
    for (int b = 0; b < n_side; ++b)
      for (int c = 0; c < n_side; ++c) {
        const Vec3 pos{(2 * a + 1) * r0 + 0.01 * r0 * u(g), (2 * b + 1) * r0 + 0.01 * r0 * u(g),
                       (2 * c + 1) * r0 + 0.01 * r0 * u(g)};
        Vec3 vel{0.01 * u(g), 0.01 * u(g), 0.01 * u(g)};
        if (id % 4 == 1) vel += Vec3{1.0 * u(g), 1.0 * u(g), 0.0};  // sliding
        const Vec3 spin = (0.02 / r0) * Vec3{u(g), u(g), u(g)};
        const std::uint32_t mat = id % 3 == 0 && !uniform ? 1u : 0u;
        const double jitter = 0.03 * u(g);
        p.add(pos, vel, uniform ? r0 : r0 * (1.0 + jitter), mat == 0 ? 1500.0 : 2500.0, mat, id, spin);
        ++id;
      }
  return p;
}

struct Copy {
  Particles p;
  ContactHistory h;
};

void expect_same(const Copy& a, const Copy& b, const std::string& what) {
  ASSERT_EQ(a.p.force.size(), b.p.force.size());
  int bad = 0;
  for (std::size_t i = 0; i < a.p.force.size() && bad < 20; ++i)
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(a.p.force[i][d], b.p.force[i][d]) << what << " force entry " << i << " component " << d;
      EXPECT_EQ(a.p.torque[i][d], b.p.torque[i][d]) << what << " torque entry " << i << " component " << d;
      bad += a.p.force[i][d] != b.p.force[i][d] || a.p.torque[i][d] != b.p.torque[i][d];
    }
  ASSERT_EQ(a.h.values.size(), b.h.values.size());
  ASSERT_EQ(a.h.active.size(), b.h.active.size());
  for (std::size_t k = 0; k < a.h.values.size() && bad < 20; ++k) {
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(a.h.values[k][d], b.h.values[k][d]) << what << " history " << k << " component " << d;
      bad += a.h.values[k][d] != b.h.values[k][d];
    }
    EXPECT_EQ(a.h.active[k], b.h.active[k]) << what << " flag " << k;
    bad += a.h.active[k] != b.h.active[k];
  }
}

struct Counts {
  std::size_t touching = 0, gaps = 0, sliding_seen = 0;
};

// Uniform: a packing of equal particles, which the lane kernel also runs as
// accumulate_pair_forces_lanes<Law, Rotation, true> (broadcast radius, mass and material).
template <class Law, bool Rotation, bool Uniform = false>
void compare(const SystemConfig& cfg, std::uint64_t seed) {
  static_assert(LaneLaw<Law>);
  System s(cfg, packing(seed, Uniform));
  const UniformParticles* found = s.uniform_particles();
  ASSERT_EQ(found != nullptr, Uniform);
  const UniformParticles equal = found ? *found : UniformParticles{};
  const Law law = make_law<Law>(cfg);
  std::mt19937_64 g(seed + 7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::size_t touching = 0, seeded = 0;
  for (int step = 0; step < 12; ++step) {
    for (int pass = 0; pass < 2; ++pass) {
      Copy base{s.particles(), s.history()};
      for (std::size_t i = 0; i < base.p.size(); ++i) {
        base.p.force[i] = {1e-9 * u(g), 1e-9 * u(g), -1e-9};
        base.p.torque[i] = Rotation ? Vec3{1e-14 * u(g), 1e-14 * u(g), 0.0} : Vec3{};
      }
      if (pass == 1 && Law::has_history) {  // histories in any direction, on any listed pair
        for (std::size_t k = 0; k < base.h.values.size(); ++k)
          if (k % 3 != 0) {
            // 1e-9 to 1e-5 m: from far below the Coulomb cap to far above it
            base.h.values[k] = std::pow(10.0, -7.0 + 2.0 * u(g)) * Vec3{u(g), u(g), u(g)};
            if (k % 7 == 0) base.h.values[k] = {};  // a flagged zero history
            base.h.active[k] = 1;
            ++seeded;
          }
      }
      Copy scalar = base, lanes = base;
      accumulate_pair_forces_scalar<Law, Rotation, false>(scalar.p, s.neighbours(), scalar.h, s.materials(), law,
                                                          s.dt(), nullptr);
      accumulate_pair_forces_lanes<Law, Rotation, false>(lanes.p, s.neighbours(), lanes.h, s.materials(), law, s.dt(),
                                                         equal);
      expect_same(scalar, lanes, "step " + std::to_string(step) + " pass " + std::to_string(pass));
      if (::testing::Test::HasFailure()) return;
      if constexpr (Uniform) {
        Copy broadcast = base;
        accumulate_pair_forces_lanes<Law, Rotation, true>(broadcast.p, s.neighbours(), broadcast.h, s.materials(), law,
                                                          s.dt(), equal);
        expect_same(scalar, broadcast, "uniform, step " + std::to_string(step) + " pass " + std::to_string(pass));
        if (::testing::Test::HasFailure()) return;
      }
      // the dispatcher of System's kernels takes the lanes
      Copy via = base;
      accumulate_pair_forces<Law, Rotation, false, Uniform>(via.p, s.neighbours(), via.h, s.materials(), law, s.dt(),
                                                            nullptr, equal);
      expect_same(scalar, via, "dispatched, step " + std::to_string(step));
      for (const std::uint8_t a : scalar.h.active) touching += a;
    }
    s.step();
  }
  if constexpr (Law::has_history) {
    EXPECT_GT(touching, 1000u);  // ~3 contacts per particle
    EXPECT_GT(seeded, 1000u);
  }
}

// Pairs of each kind occur: touching, gaps in range, out of range, across a face, sliding.
TEST(LaneKernel, ConfigurationCoversTheCases) {
  const SystemConfig cfg = config_for(true, true, CohesionModel::modified, CoulombCap::total_normal);
  System s(cfg, packing(1));
  s.run(5);
  const auto& p = s.particles();
  const auto& nl = s.neighbours();
  std::size_t touching = 0, gap = 0, out = 0, ghost = 0, sliding = 0;
  const MaterialTable& m = s.materials();
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for (std::uint32_t k = nl.first()[i]; k < nl.first()[i + 1]; ++k) {
      const std::uint32_t j = nl.partner()[k];
      const double dist = norm(p.x[i] - p.x[j]), sum = p.radius[i] + p.radius[j];
      if (dist >= 1.25 * sum) ++out;
      else if (dist < sum) {
        ++touching;
        ghost += j >= p.n_owned;
        // sliding: the stored displacement sits on the cap, |S_t t| ~ mu |f_n| (within 1 %)
        const PairConstants& pc = m(p.material[i], p.material[j]);
        const double delta = sum - dist, r_eff = p.radius[i] * p.radius[j] / sum;
        const double fn = 4.0 / 3.0 * pc.y_eff * std::sqrt(r_eff) * delta * std::sqrt(delta);
        const double st = 8.0 * pc.g_eff * std::sqrt(r_eff * delta);
        if (st * norm(s.history().values[k]) > 0.5 * pc.friction * fn) ++sliding;
      } else ++gap;
    }
  std::printf("touching %zu (across a face %zu, loaded to > half the cap %zu), gaps in range %zu, out of range %zu\n",
              touching, ghost, sliding, gap, out);
  EXPECT_GT(touching, 250u);
  EXPECT_GT(ghost, 30u);
  EXPECT_GT(sliding, 20u);
  EXPECT_GT(gap, 100u);
  EXPECT_GT(out, 100u);
}

using Hn = HertzNormal;
template <class T, class C>
using L = PairLaw<Hn, T, C>;

TEST(LaneKernel, FrictionlessNoCohesion) {
  compare<L<NoTangential, NoCohesion>, false>(config_for(false, false, CohesionModel::none, CoulombCap::total_normal), 2);
  compare<L<NoTangential, NoCohesion>, true>(config_for(false, true, CohesionModel::none, CoulombCap::total_normal), 3);
}
TEST(LaneKernel, FrictionlessPlainVdw) {
  compare<L<NoTangential, PlainVdw>, false>(config_for(false, false, CohesionModel::plain, CoulombCap::total_normal), 4);
  compare<L<NoTangential, PlainVdw>, true>(config_for(false, true, CohesionModel::plain, CoulombCap::total_normal), 5);
}
TEST(LaneKernel, FrictionlessModifiedVdw) {
  compare<L<NoTangential, ModifiedVdw>, false>(
      config_for(false, false, CohesionModel::modified, CoulombCap::total_normal), 6);
  compare<L<NoTangential, ModifiedVdw>, true>(config_for(false, true, CohesionModel::modified, CoulombCap::total_normal),
                                              7);
}
TEST(LaneKernel, MindlinNoCohesion) {
  compare<L<MindlinTangential, NoCohesion>, false>(
      config_for(true, false, CohesionModel::none, CoulombCap::total_normal), 8);
  compare<L<MindlinTangential, NoCohesion>, true>(config_for(true, true, CohesionModel::none, CoulombCap::total_normal),
                                                  9);
  // the cap on the elastic Hertz part only
  compare<L<MindlinTangential, NoCohesion>, true>(
      config_for(true, true, CohesionModel::none, CoulombCap::elastic_normal), 10);
}
TEST(LaneKernel, MindlinPlainVdw) {
  compare<L<MindlinTangential, PlainVdw>, false>(
      config_for(true, false, CohesionModel::plain, CoulombCap::total_normal), 11);
  compare<L<MindlinTangential, PlainVdw>, true>(config_for(true, true, CohesionModel::plain, CoulombCap::total_normal),
                                                12);
}
TEST(LaneKernel, MindlinModifiedVdw) {
  compare<L<MindlinTangential, ModifiedVdw>, false>(
      config_for(true, false, CohesionModel::modified, CoulombCap::total_normal), 13);
  compare<L<MindlinTangential, ModifiedVdw>, true>(
      config_for(true, true, CohesionModel::modified, CoulombCap::total_normal), 14);
  compare<L<MindlinTangential, ModifiedVdw>, true>(
      config_for(true, true, CohesionModel::modified, CoulombCap::elastic_normal), 15);
}

// Equal particles: the lanes with broadcast radius, mass and pair constants (the kernel
// System picks for them) against the scalar kernel, for every law and rotation on/off.
TEST(LaneKernel, UniformParticlesBroadcastBitForBit) {
  for (const bool rotation : {false, true}) {
    const auto cfg = [&](bool friction, CohesionModel c) {
      SystemConfig k = config_for(friction, rotation, c, CoulombCap::total_normal);
      k.materials.resize(1);
      return k;
    };
    if (rotation) {
      compare<L<NoTangential, NoCohesion>, true, true>(cfg(false, CohesionModel::none), 21);
      compare<L<NoTangential, ModifiedVdw>, true, true>(cfg(false, CohesionModel::modified), 22);
      compare<L<MindlinTangential, NoCohesion>, true, true>(cfg(true, CohesionModel::none), 23);
      compare<L<MindlinTangential, PlainVdw>, true, true>(cfg(true, CohesionModel::plain), 24);
      compare<L<MindlinTangential, ModifiedVdw>, true, true>(cfg(true, CohesionModel::modified), 25);
    } else {
      compare<L<NoTangential, PlainVdw>, false, true>(cfg(false, CohesionModel::plain), 26);
      compare<L<MindlinTangential, NoCohesion>, false, true>(cfg(true, CohesionModel::none), 27);
      compare<L<MindlinTangential, ModifiedVdw>, false, true>(cfg(true, CohesionModel::modified), 28);
    }
  }
}

// System finds equal particles once per run: one radius, mass and material, or not.
TEST(LaneKernel, SystemFindsUniformParticles) {
  SystemConfig one = config_for(true, true, CohesionModel::none, CoulombCap::total_normal);
  one.materials.resize(1);
  const System uniform(one, packing(31, true));
  const UniformParticles* found = uniform.uniform_particles();
  ASSERT_TRUE(found != nullptr);
  if (found) {
    EXPECT_EQ(found->radius, r0);
    EXPECT_EQ(found->material, 0u);
    EXPECT_EQ(found->inv_mass, uniform.particles().inv_mass[0]);
  }
  // one particle differs in radius, in density (mass) or in material: gathered per pair
  for (int what = 0; what < 3; ++what) {
    const Particles equal = packing(31, true);
    SystemConfig c = config_for(true, true, CohesionModel::none, CoulombCap::total_normal);
    if (what != 2) c.materials.resize(1);  // what == 2: particle 5 of the second material, same density
    Particles p;
    for (std::size_t i = 0; i < equal.n_owned; ++i) {
      const bool odd = i == 5;
      p.add(equal.x[i], equal.v[i], odd && what == 0 ? 0.99 * r0 : r0, odd && what == 1 ? 1600.0 : 1500.0,
            odd && what == 2 ? 1u : 0u, equal.id[i], equal.omega[i]);
    }
    const System mixed(c, std::move(p));
    EXPECT_TRUE(mixed.uniform_particles() == nullptr) << "case " << what;
  }
}

}  // namespace
}  // namespace cgcm::dem
