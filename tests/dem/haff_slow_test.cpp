// Larger homogeneous-cooling runs (label slow): 8000 spheres, longer cooling, and the
// paper's soft stiffness reported beside the stiff one. Tolerances as in haff_test.cpp.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/dem/haff.hpp"

namespace cgcm::dem {
namespace {

double carnahan_starling(double phi) { return (1 - phi / 2) / std::pow(1 - phi, 3); }

TEST(HomogeneousCoolingLarge, DiluteBothFrictionModels) {
  for (bool friction : {false, true}) {
    const auto r = testing::haff_cooling(20, 0.1, friction, 1e8, 0.2, 0.3, 0.2);
    std::printf("  N 8000 phi 0.1 %s: slope / Haff = %.4f (T fell to %.2f)\n", friction ? "mu 0.5" : "mu 0",
                r.slope_measured / r.slope_haff, r.t_over_t0_end);
    EXPECT_NEAR(r.slope_measured / r.slope_haff, 1.0, 0.05);
  }
}

TEST(HomogeneousCoolingLarge, ModerateBothFrictionModels) {
  const double phi = 0.3;
  for (bool friction : {false, true}) {
    const auto r = testing::haff_cooling(20, phi, friction, 1e8, 0.2, 0.25, 0.3);
    const double cs = r.slope_haff * carnahan_starling(phi) / testing::g0_eq_3_6(phi);
    std::printf("  N 8000 phi 0.3 %s: slope / Haff(CS) = %.4f, / Haff(eq. 3.6) = %.4f\n",
                friction ? "mu 0.5" : "mu 0", r.slope_measured / cs, r.slope_measured / r.slope_haff);
    EXPECT_NEAR(r.slope_measured / cs, 1.0, 0.06);
  }
}

TEST(HomogeneousCoolingLarge, SoftParticlesReported) {
  // Y = 1e6 Pa (the paper's): reported for the README, asserted only to be slower than
  // the stiff-particle rate (finite contact time lowers the collision frequency)
  for (double phi : {0.1, 0.3}) {
    const auto soft = testing::haff_cooling(16, phi, false, 1e6, 0.2, 0.5, 0.2);
    const auto stiff = testing::haff_cooling(16, phi, false, 1e8, 0.2, 0.5, 0.2);
    std::printf("  phi %.1f: slope / Haff(eq. 3.6): Y 1e6 %.4f, Y 1e8 %.4f\n", phi,
                soft.slope_measured / soft.slope_haff, stiff.slope_measured / stiff.slope_haff);
    EXPECT_LT(soft.slope_measured / soft.slope_haff, stiff.slope_measured / stiff.slope_haff);
  }
}

}  // namespace
}  // namespace cgcm::dem
