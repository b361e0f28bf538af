// The long version of sheared_gas_test (ctest -L slow): 8000 spheres, strain 5 to the steady
// state and 24 strain units averaged, at phi = 0.3 and at the denser phi = 0.45.
// Tolerances and their reasons: sheared_gas_test.cpp.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/dem/sheared_gas.hpp"

namespace cgcm::dem {
namespace {

void report(const char* what, const testing::ShearedGasResult& r) {
  std::printf("%s: T = %.4g m^2/s^2, gamma_dot d / sqrt(T) = %.3g, p = %.4g Pa, tau = %.4g Pa, p / eq. (3.5) = %.4f "
              "+- %.4f, mu_s / eq. (3.10) = %.4f +- %.4f\n",
              what, r.T, r.rate_star, r.pressure, r.tau, r.p_ratio, r.p_scatter, r.mu_ratio, r.mu_scatter);
}

TEST(ShearedGasSlow, Phi03) {
  const auto r = testing::sheared_gas_against_closures(20, 0.3, 2000.0, 5.0, 24.0, 8);
  report("phi = 0.3, N = 8000", r);
  EXPECT_LT(r.p_scatter, 0.02);
  EXPECT_LT(r.mu_scatter, 0.03);
  EXPECT_NEAR(r.p_ratio, 1.0, 0.10);
  EXPECT_NEAR(r.mu_ratio, 1.0, 0.15);
}

TEST(ShearedGasSlow, Phi045) {
  const auto r = testing::sheared_gas_against_closures(20, 0.45, 1000.0, 5.0, 24.0, 8);
  report("phi = 0.45, N = 8000", r);
  EXPECT_LT(r.p_scatter, 0.02);
  EXPECT_LT(r.mu_scatter, 0.03);
  EXPECT_NEAR(r.p_ratio, 1.0, 0.10);
  EXPECT_NEAR(r.mu_ratio, 1.0, 0.15);
}

}  // namespace
}  // namespace cgcm::dem
