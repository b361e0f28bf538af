// The element-wise velocity-Verlet half steps of equal particles (verlet.hpp) against the
// per-particle loops System::advance runs for unequal ones, bit for bit: every component of
// v, x, f (kick_drift), of the spins and torques (kick_reset), and of the second kick
// (kick_sum) compared with EXPECT_EQ on the bits, for particle counts that leave every tail
// of the four-wide and twelve-wide loops (0-13 particles and 1000). The largest |v|^2 must
// be the scalar loop's, and the sum of kick_sum must be non-finite exactly when one kicked
// value or one element of the extra array is.
#include "solver/dem/verlet.hpp"

#include "solver/dem/granular_gas.hpp"
#include "solver/dem/system.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace cgcm::dem {
namespace {

std::vector<Vec3> random_vectors(std::size_t n, double scale, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> a(n);
  for (Vec3& q : a) q = Vec3{scale * u(rng), scale * u(rng), scale * u(rng)};
  return a;
}

void expect_same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int d = 0; d < 3; ++d)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a[i][d]), std::bit_cast<std::uint64_t>(b[i][d]))
          << what << "[" << i << "][" << d << "]: " << a[i][d] << " vs " << b[i][d];
}

const std::size_t counts[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 1000};

TEST(Verlet, KickDriftIsThePerParticleLoop) {
  std::mt19937_64 rng(11);
  const double h = 0.5 * 3.7e-7, inv_m = 1.0 / 3.3e-10, mass = 3.3e-10, dt = 3.7e-7;
  const Vec3 g{0.0, 0.0, -9.81};
  for (std::size_t n : counts) {
    std::vector<Vec3> x = random_vectors(n, 1e-3, rng), v = random_vectors(n, 0.3, rng),
                      f = random_vectors(n, 1e-8, rng), ext = random_vectors(n, 1e-9, rng);
    std::vector<Vec3> x1 = x, v1 = v, f1 = f;
    double max_v2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {  // System::advance's loop for unequal particles
      v1[i] += (h * inv_m) * f1[i];
      x1[i] += dt * v1[i];
      max_v2 = std::max(max_v2, norm2(v1[i]));
      f1[i] = ext[i] + mass * g;
    }
    const double got = verlet::kick_drift(v.data(), x.data(), f.data(), ext.data(), n, h * inv_m, dt, mass * g);
    expect_same_bits(v, v1, "v");
    expect_same_bits(x, x1, "x");
    expect_same_bits(f, f1, "f");
    EXPECT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(max_v2)) << "n = " << n;
  }
}

TEST(Verlet, KickResetIsThePerParticleLoop) {
  std::mt19937_64 rng(12);
  const double c = 0.5 * 3.7e-7 / 4.6e-20;
  for (std::size_t n : counts) {
    std::vector<Vec3> w = random_vectors(n, 100.0, rng), t = random_vectors(n, 1e-13, rng);
    std::vector<Vec3> w1 = w, t1 = t;
    for (std::size_t i = 0; i < n; ++i) {
      w1[i] += c * t1[i];
      t1[i] = {};
    }
    verlet::kick_reset(w.data(), t.data(), n, c);
    expect_same_bits(w, w1, "omega");
    expect_same_bits(t, t1, "torque");
  }
}

TEST(Verlet, KickSumIsThePerParticleLoopAndTellsNonFinite) {
  std::mt19937_64 rng(13);
  const double c = 0.5 * 3.7e-7 / 3.3e-10;
  for (std::size_t n : counts) {
    std::vector<Vec3> v = random_vectors(n, 0.3, rng), f = random_vectors(n, 1e-8, rng),
                      x = random_vectors(n, 1e-3, rng);
    std::vector<Vec3> v1 = v;
    for (std::size_t i = 0; i < n; ++i) v1[i] += c * f[i];
    const double s = verlet::kick_sum(v.data(), f.data(), x.data(), n, c);
    expect_same_bits(v, v1, "v");
    EXPECT_TRUE(std::isfinite(s));
    if (n == 0) continue;
    for (int where = 0; where < 2; ++where) {  // a NaN force (kicked value) or a NaN position
      std::vector<Vec3> v2 = v1, f2 = f, x2 = x;
      const std::size_t i = n - 1;  // the last particle: in the tail where n is not a multiple of 4
      (where == 0 ? f2 : x2)[i].z = std::numeric_limits<double>::quiet_NaN();
      EXPECT_FALSE(std::isfinite(verlet::kick_sum(v2.data(), f2.data(), x2.data(), n, c))) << "n = " << n;
      std::vector<Vec3> v3 = v1, f3 = f;
      f3[0].x = std::numeric_limits<double>::infinity();
      EXPECT_FALSE(std::isfinite(verlet::kick_sum(v3.data(), f3.data(), nullptr, n, c))) << "n = " << n;
    }
  }
}

// The fused end-of-step / start-of-step passes (System::run) are kick_sum then kick_drift, and
// kick_sum then kick_reset, bit for bit; their sums are non-finite exactly when kick_sum's are.
TEST(Verlet, KickKickIsKickSumThenTheNextHalfStep) {
  std::mt19937_64 rng(13);
  const double c = 0.5 * 3.7e-7 / 3.3e-10, dt = 3.7e-7, cw = 0.5 * 3.7e-7 / 1.2e-18;
  const Vec3 body = 3.3e-10 * Vec3{0.0, 0.0, -9.81};
  for (std::size_t n : counts) {
    std::vector<Vec3> x = random_vectors(n, 1e-3, rng), v = random_vectors(n, 0.3, rng),
                      f = random_vectors(n, 1e-8, rng), ext = random_vectors(n, 1e-9, rng),
                      w = random_vectors(n, 50.0, rng), t = random_vectors(n, 1e-15, rng);
    std::vector<Vec3> x1 = x, v1 = v, f1 = f, w1 = w, t1 = t;
    const double sum = verlet::kick_sum(v1.data(), f1.data(), x1.data(), n, c);
    const double max_v2 = verlet::kick_drift(v1.data(), x1.data(), f1.data(), ext.data(), n, c, dt, body);
    const double sum_w = verlet::kick_sum(w1.data(), t1.data(), nullptr, n, cw);
    verlet::kick_reset(w1.data(), t1.data(), n, cw);
    const verlet::KickKick kk = verlet::kick_kick_drift(v.data(), x.data(), f.data(), ext.data(), n, c, dt, body);
    const double kw = verlet::kick_kick_reset(w.data(), t.data(), n, cw);
    expect_same_bits(v, v1, "v");
    expect_same_bits(x, x1, "x");
    expect_same_bits(f, f1, "f");
    expect_same_bits(w, w1, "omega");
    expect_same_bits(t, t1, "torque");
    EXPECT_EQ(std::bit_cast<std::uint64_t>(kk.max_v2), std::bit_cast<std::uint64_t>(max_v2)) << "n = " << n;
    EXPECT_TRUE(std::isfinite(kk.sum) && std::isfinite(sum) && std::isfinite(kw) && std::isfinite(sum_w));
    if (n > 0) {  // one non-finite force makes the first kick's sum non-finite
      std::vector<Vec3> x2 = x, v2 = v, f2 = f, w2 = w, t2 = t;
      f2[n / 2].y = std::numeric_limits<double>::quiet_NaN();
      EXPECT_FALSE(std::isfinite(verlet::kick_kick_drift(v2.data(), x2.data(), f2.data(), ext.data(), n, c, dt, body).sum));
      t2[n - 1].z = std::numeric_limits<double>::infinity();
      EXPECT_FALSE(std::isfinite(verlet::kick_kick_reset(w2.data(), t2.data(), n, cw)));
    }
  }
}

// System::run (fused half kicks for equal particles) is step() n times, bit for bit: every
// position, velocity, spin, force, torque and tangential history after 0, 1 and 400 steps of a
// frictional granular gas with rotation, cohesion, gravity and external forces (rebuilds
// included), and the counters.
TEST(Verlet, SystemRunIsStepByStep) {
  for (std::size_t n_steps : {0u, 1u, 2u, 400u})
    for (bool rotation : {true, false}) {
      PeriodicBox box;
      Particles p = granular_gas(8, 75e-6, 0.3, 1500.0, 0.4, 5, box);
      for (std::size_t i = 0; i < p.n_owned; ++i) p.external_force[i] = Vec3{1e-9 * double(i % 7), 0.0, 2e-9};
      SystemConfig c;
      c.box = box;
      c.effects = {true, rotation, CohesionModel::modified};
      c.modified_vdw = {4e-18, std::pow(1e6 / 7e10, 0.4), 1e-9, 1.641e-7, 1.548e-7};
      c.gravity = {0.0, 0.0, -9.81};
      System a(c, p), b(c, p);
      ASSERT_NE(a.uniform_particles(), nullptr);  // the fused path
      a.run(n_steps);
      for (std::size_t k = 0; k < n_steps; ++k) b.step();
      EXPECT_EQ(a.steps(), b.steps());
      EXPECT_EQ(a.rebuilds(), b.rebuilds());
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.time()), std::bit_cast<std::uint64_t>(b.time()));
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.displacement_bound()), std::bit_cast<std::uint64_t>(b.displacement_bound()));
      const Particles &pa = a.particles(), &pb = b.particles();
      expect_same_bits(pa.x, pb.x, "x");
      expect_same_bits(pa.v, pb.v, "v");
      expect_same_bits(pa.omega, pb.omega, "omega");
      expect_same_bits(pa.force, pb.force, "force");
      expect_same_bits(pa.torque, pb.torque, "torque");
      expect_same_bits(a.history().values, b.history().values, "history");
      if (n_steps == 400) {
        EXPECT_GT(a.rebuilds(), 2u) << "rotation " << rotation;
      }
    }
}

}  // namespace
}  // namespace cgcm::dem
