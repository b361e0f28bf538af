// The long version of sheared_gas_test (ctest -L slow): 8000 spheres, strain 5 to the steady
// state and 24 strain units averaged, at phi = 0.3 and at the denser phi = 0.45.
// Tolerances and their reasons: sheared_gas_test.cpp.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/dem/sheared_gas.hpp"

namespace cgcm::dem {
namespace {

// The same tolerances at both phi (their reasons: sheared_gas_test.cpp).
void expect_table2(const testing::ShearedGasResult& r, const char* what) {
  testing::report(what, r);
  EXPECT_LT(r.p_scatter, 0.02);
  EXPECT_LT(r.mu_scatter, 0.03);
  EXPECT_NEAR(r.p_ratio, 1.0, 0.10);
  EXPECT_NEAR(r.mu_ratio, 1.0, 0.15);
}

TEST(ShearedGasSlow, Phi03) {
  expect_table2(testing::sheared_gas_against_closures(20, 0.3, 2000.0, 5.0, 24.0, 8), "phi = 0.3, N = 8000");
}

TEST(ShearedGasSlow, Phi045) {
  expect_table2(testing::sheared_gas_against_closures(20, 0.45, 1000.0, 5.0, 24.0, 8), "phi = 0.45, N = 8000");
}

}  // namespace
}  // namespace cgcm::dem
