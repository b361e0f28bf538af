// Homogeneous simple shear of the paper's particles (e_p = 0.9, mu_p = 0.5, Y^S = 1 MPa)
// at phi = 0.3 without gas or gravity: the measured p / (rho_s H(phi) T) and
// mu_s = tau / gamma_dot over mu_s,c of eq. (3.10), both at the measured T.
//
// Tolerance: 10 % for p, 15 % for mu_s. The statistical error of these short runs is
// 1-1.5 % (block standard error, printed below); the rest is what the closures are: fits to
// fluidized-suspension data whose scatter around eqs. (3.5) and (3.10) in figs. 3(b) and
// 7(a) is ~10-20 %, with g0 of eq. (3.6), which exceeds Carnahan-Starling by 12 % at
// phi = 0.3 (a ~9 % higher collisional pressure; Haff cooling in solver/dem/README.md
// follows Carnahan-Starling there), soft contacts (with Y^S = 1 MPa Haff cooling at
// phi = 0.3 is 0.77 of the hard-sphere rate: contacts last a sizeable part of the free
// time) and gamma_dot d / sqrt(T) = 1.7, where inelastic simple shear is non-Newtonian
// (normal-stress differences, shear thinning; Santos, Garzo & Dufty, PRE 69, 061303,
// 2004). Measured (2026-12-17): 0.975 +- 0.008 and 0.954 +- 0.015; the slow test
// (sheared_gas_slow_test.cpp: 8000 spheres, 4x the averaging, also phi = 0.45).
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/dem/sheared_gas.hpp"

namespace cgcm::dem {
namespace {

TEST(ShearedGas, PressureAndViscosityAgainstTable2) {
  // 2197 spheres, strain 3 to the sheared steady state, then 6 strain units averaged
  const auto r = testing::sheared_gas_against_closures(13, 0.3, 2000.0, 3.0, 6.0);
  testing::report("phi = 0.3, N = 2197", r);
  EXPECT_LT(r.p_scatter, 0.03);
  EXPECT_LT(r.mu_scatter, 0.04);
  EXPECT_NEAR(r.p_ratio, 1.0, 0.10);
  EXPECT_NEAR(r.mu_ratio, 1.0, 0.15);
}

}  // namespace
}  // namespace cgcm::dem
