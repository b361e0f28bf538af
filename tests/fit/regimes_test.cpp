// The regime rule of the two-branch closures (regimes.hpp): active branch by hand, the split
// search plus fixed point on exact and on one-regime data.
#include <gtest/gtest.h>

#include <cmath>

#include "figures/fit/regimes.hpp"

using namespace cgcm::fit;

TEST(Regimes, ActiveBranchIsTheSmallerOne) {
  // min(2 f, 3 h): f = (1, 1, 3), h = (1, 0.5, 2) -> 2 vs 3 (first), 2 vs 1.5 (second), 6 vs 6 (tie: first)
  const std::vector<double> f{1, 1, 3}, h{1, 0.5, 2};
  const auto b = active_branches(f, h, 2.0, 3.0);
  EXPECT_EQ(b, (std::vector<Branch>{Branch::first, Branch::second, Branch::first}));
  // an infinite coefficient is never active
  EXPECT_EQ(active_branches(f, h, HUGE_VAL, 3.0), (std::vector<Branch>(3, Branch::second)));
}

TEST(Regimes, ExactTwoBranchDataGiveTheCoefficientsAndTheTrueSplit) {
  // y = min(a T, b sqrt(T)), a = 4, b = 0.02: crossover at sqrt(T) = b/a = 5e-3, T = 2.5e-5
  const double a = 4.0, b = 0.02;
  std::vector<double> y, se, f, h;
  std::vector<Branch> truth;
  for (int k = 0; k < 40; ++k) {
    const double T = 1e-7 * std::pow(10.0, 0.1 * k);  // 1e-7 ... 8e-4
    f.push_back(T);
    h.push_back(std::sqrt(T));
    y.push_back(std::min(a * T, b * std::sqrt(T)));
    se.push_back(0.01 * y.back());
    truth.push_back(a * T <= b * std::sqrt(T) ? Branch::first : Branch::second);
  }
  const MinOfTwoFit r = fit_min_of_two(y, se, f, h);
  ASSERT_TRUE(r.first.determined && r.second.determined);
  EXPECT_NEAR(r.first.value[0], a, 1e-12 * a);
  EXPECT_NEAR(r.second.value[0], b, 1e-12 * b);
  EXPECT_EQ(r.branch, truth);
  EXPECT_TRUE(r.fixed_point);
  EXPECT_EQ(r.n_first, 24u);  // T < 2.5e-5: k = 0..23
  EXPECT_EQ(r.n_second, 16u);
  EXPECT_NEAR(r.chi2_min_model, 0.0, 1e-18);
}

TEST(Regimes, DataInOneBranchOnlyLeaveTheOtherNotDetermined) {
  std::vector<double> y, se, f, h;
  for (int k = 0; k < 10; ++k) {
    const double T = 1e-3 * (1 + k);
    f.push_back(T);
    h.push_back(std::sqrt(T));
    y.push_back(0.02 * std::sqrt(T));  // all collisional
    se.push_back(0.01 * y.back());
  }
  const MinOfTwoFit r = fit_min_of_two(y, se, f, h);
  EXPECT_EQ(r.n_first, 0u);
  EXPECT_FALSE(r.first.determined);
  ASSERT_TRUE(r.second.determined);
  EXPECT_NEAR(r.second.value[0], 0.02, 1e-14);
  EXPECT_THROW((void)fit_min_of_two(std::vector<double>{1.0}, std::vector<double>{1.0}, std::vector<double>{0.0},
                                    std::vector<double>{1.0}),
               std::invalid_argument);
}
