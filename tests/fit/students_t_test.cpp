// Student t quantiles (Boost.Math behind figures/fit/students_t.hpp) against the printed
// tables (e.g. Abramowitz & Stegun table 26.10) and closed forms for 1 and 2 dof.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "figures/fit/students_t.hpp"

using namespace cgcm::fit;

TEST(StudentT, TwoSidedQuantilesMatchTheTables) {
  EXPECT_NEAR(student_t_quantile_two_sided(0.95, 1), 12.7062, 1e-4);
  EXPECT_NEAR(student_t_quantile_two_sided(0.95, 2), 4.3027, 1e-4);
  EXPECT_NEAR(student_t_quantile_two_sided(0.95, 5), 2.5706, 1e-4);
  EXPECT_NEAR(student_t_quantile_two_sided(0.95, 10), 2.2281, 1e-4);
  EXPECT_NEAR(student_t_quantile_two_sided(0.95, 30), 2.0423, 1e-4);
  EXPECT_NEAR(student_t_quantile_two_sided(0.99, 10), 3.1693, 1e-4);
  EXPECT_NEAR(student_t_quantile_two_sided(0.95, 1e7), 1.95996, 1e-4);  // the normal limit
  EXPECT_THROW((void)student_t_quantile_two_sided(0.95, 0.5), std::invalid_argument);
}

TEST(StudentT, ClosedForms) {
  // 1 dof: t = tan(pi (level/2)); 2 dof: t = sqrt(2/(a (2 - a)) - 2), a = 1 - level
  EXPECT_NEAR(student_t_quantile_two_sided(0.95, 1) / std::tan(0.475 * std::numbers::pi), 1.0, 1e-14);
  EXPECT_NEAR(student_t_quantile_two_sided(0.95, 2) / std::sqrt(2.0 / (0.05 * 1.95) - 2.0), 1.0, 1e-14);
  // t with 1 dof is Cauchy: P(|t| > 1) = 1/2
  EXPECT_NEAR(student_t_two_sided_p(1.0, 1.0), 0.5, 1e-13);
  // t with 2 dof: P(|t| > t0) = 1 - t0 / sqrt(2 + t0^2)
  EXPECT_NEAR(student_t_two_sided_p(3.0, 2.0), 1.0 - 3.0 / std::sqrt(11.0), 1e-13);
}
