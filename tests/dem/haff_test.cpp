// Homogeneous cooling (no gas, no gravity) against Haff's law, haff.hpp.
// Stiffness Y = 1e8 Pa keeps the contact time below ~5 % of the free time, as the
// kinetic theory assumes (at the paper's Y = 1e6 Pa it is ~30 % at phi = 0.3, and the
// cooling is ~25 % slower than predicted: see solver/dem/README.md).
// Tolerances, fixed before the runs: 5 % at phi = 0.1 (finite-N noise ~1 %, finite
// contact time ~1 %); 6 % at phi = 0.3, compared with Carnahan-Starling g0, since the
// Enskog collision rate itself is good to a few per cent there. Against g0 of eq. (3.6)
// at phi = 0.3 the measured rate is ~12-15 % lower: eq. (3.6) exceeds
// Carnahan-Starling by 12 % at phi = 0.3; that comparison is printed, not asserted.
// Frictional runs start with rotational temperature equal to the translational one
// (e_eff describes the rotation-translation balance, not the spin-up from rest).
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/dem/haff.hpp"

namespace cgcm::dem {
namespace {

double carnahan_starling(double phi) { return (1 - phi / 2) / std::pow(1 - phi, 3); }

TEST(HomogeneousCooling, DiluteFrictionless) {
  const auto r = testing::haff_cooling(10, 0.1, false, 1e8, 0.2, 0.6, 0.2);
  std::printf("  phi 0.1 frictionless: slope / Haff = %.4f (T fell to %.2f)\n", r.slope_measured / r.slope_haff,
              r.t_over_t0_end);
  EXPECT_NEAR(r.slope_measured / r.slope_haff, 1.0, 0.05);
}

TEST(HomogeneousCooling, DiluteFrictional) {
  const auto r = testing::haff_cooling(10, 0.1, true, 1e8, 0.2, 0.4, 0.3);
  std::printf("  phi 0.1 frictional (mu 0.5): slope / Haff(e_eff) = %.4f (T fell to %.2f)\n",
              r.slope_measured / r.slope_haff, r.t_over_t0_end);
  EXPECT_NEAR(r.slope_measured / r.slope_haff, 1.0, 0.05);
}

TEST(HomogeneousCooling, ModerateFrictionless) {
  const double phi = 0.3;
  const auto r = testing::haff_cooling(12, phi, false, 1e8, 0.2, 0.5, 0.15);
  const double cs = r.slope_haff * carnahan_starling(phi) / testing::g0_eq_3_6(phi);
  std::printf("  phi 0.3 frictionless: slope / Haff(CS g0) = %.4f, / Haff(eq. 3.6 g0) = %.4f\n",
              r.slope_measured / cs, r.slope_measured / r.slope_haff);
  EXPECT_NEAR(r.slope_measured / cs, 1.0, 0.06);
}

TEST(HomogeneousCooling, ModerateFrictional) {
  const double phi = 0.3;
  const auto r = testing::haff_cooling(12, phi, true, 1e8, 0.2, 0.3, 0.3);
  const double cs = r.slope_haff * carnahan_starling(phi) / testing::g0_eq_3_6(phi);
  std::printf("  phi 0.3 frictional (mu 0.5): slope / Haff(CS g0, e_eff) = %.4f, / Haff(eq. 3.6 g0) = %.4f\n",
              r.slope_measured / cs, r.slope_measured / r.slope_haff);
  EXPECT_NEAR(r.slope_measured / cs, 1.0, 0.06);
}

}  // namespace
}  // namespace cgcm::dem
