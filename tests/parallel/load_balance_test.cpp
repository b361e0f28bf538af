// Load balance of a processor grid (load_balance.hpp), without MPI: even planes share a
// uniform state evenly and a clustered one unevenly; planes balanced along z share the
// clustered one evenly, on gas cell faces, with every slab at least the ghost range thick,
// and no worse than a brute-force search of every cut.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "solver/parallel/load_balance.hpp"

namespace cgcm::parallel {
namespace {

const Vec3 kBox{1.0, 1.0, 4.0};
const std::array<int, 3> kCells{8, 8, 32};

std::vector<Vec3> positions(std::size_t n, double clumped_fraction, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    // a fraction in a plug at 0.2 < z / L_z < 0.5, the rest uniform
    const double z = static_cast<double>(i) < clumped_fraction * static_cast<double>(n) ? kBox.z * (0.2 + 0.3 * u(rng)) : kBox.z * u(rng);
    x[i] = {kBox.x * u(rng), kBox.y * u(rng), z};
  }
  return x;
}

TEST(LoadBalance, EvenPlanesShareAUniformStateEvenly) {
  const auto x = positions(200000, 0.0, 1);
  const Load l = load(even_planes({1, 2, 4}, kBox, kCells), x);
  EXPECT_EQ(l.counts.size(), 8u);
  EXPECT_LT(l.max_over_mean, 1.02);
}

TEST(LoadBalance, BalancedZPlanesShareAPlugEvenly) {
  const auto x = positions(100000, 0.6, 2);
  const Planes even = even_planes({1, 1, 4}, kBox, kCells);
  const double ghost = 0.3;  // 2.4 cells of 0.125: slabs of at least 3 cells
  const Planes bal = balanced_planes(even, kBox, kCells, 2, x, ghost);
  const double e = load(even, x).max_over_mean, b = load(bal, x).max_over_mean;
  EXPECT_GT(e, 2.0);
  // one cell layer of the plug holds ~1/4 of a slab's mean load: planes on cell faces cannot
  // split finer (the brute force below confirms the optimum)
  EXPECT_LT(b, 1.15);
  const double cell = kBox.z / kCells[2];
  for (std::size_t k = 0; k + 1 < bal.at[2].size(); ++k) {
    EXPECT_GE(bal.at[2][k + 1] - bal.at[2][k], ghost - 1e-12);
    const double c = bal.at[2][k] / cell;
    EXPECT_NEAR(c, std::round(c), 1e-9) << "plane " << k << " is not on a cell face";
  }
  // the dynamic programme's optimum equals a brute force over every cut of 32 layers in 4
  long best = -1;
  for (int a = 3; a <= 32; ++a)
    for (int b2 = a + 3; b2 <= 32; ++b2)
      for (int c = b2 + 3; c + 3 <= 32; ++c) {
        Planes p = even;
        p.at[2] = {0.0, a * cell, b2 * cell, c * cell, kBox.z};
        const auto counts = load(p, x).counts;
        const long m = *std::max_element(counts.begin(), counts.end());
        if (best < 0 || m < best) best = m;
      }
  const auto counts = load(bal, x).counts;
  EXPECT_EQ(*std::max_element(counts.begin(), counts.end()), best);
}

TEST(LoadBalance, SlabsThatCannotHoldTheGhostRangeAreAClearError) {
  const auto x = positions(1000, 0.0, 3);
  EXPECT_THROW((void)balanced_planes(even_planes({1, 1, 16}, kBox, kCells), kBox, kCells, 2, x, 0.3),
               std::invalid_argument);  // 16 slabs of 3 cells do not fit 32
}

}  // namespace
}  // namespace cgcm::parallel
