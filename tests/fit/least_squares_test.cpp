// Weighted linear least squares: the fit's result (chi2/dof scaling, dof, not-determined cases)
// against cgcm_analysis' straight line (the same solver, figures/analysis/least_squares.cpp,
// checked by hand in tests/analysis); Levenberg-Marquardt (Eigen's MINPACK port) on a
// nonlinear model with known answer.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "figures/analysis/least_squares.hpp"
#include "figures/fit/nonlinear_least_squares.hpp"

using namespace cgcm::fit;

TEST(LeastSquares, StraightLineMatchesTheAnalysisFit) {
  const std::vector<double> x{0, 1, 2, 3, 4}, y{1.1, 2.8, 5.2, 6.9, 9.3}, s{0.2, 0.1, 0.3, 0.2, 0.4};
  const auto ref = cgcm::analysis::fit_line(x, y, s);
  Eigen::MatrixXd X(5, 2);
  Eigen::VectorXd yy(5), ss(5);
  for (int i = 0; i < 5; ++i) {
    X(i, 0) = 1.0;
    X(i, 1) = x[static_cast<std::size_t>(i)];
    yy[i] = y[static_cast<std::size_t>(i)];
    ss[i] = s[static_cast<std::size_t>(i)];
  }
  const auto r = weighted_linear_least_squares(X, yy, ss);
  ASSERT_TRUE(r.determined) << r.reason;
  EXPECT_NEAR(r.value[0], ref.intercept, 1e-12);
  EXPECT_NEAR(r.value[1], ref.slope, 1e-12);
  EXPECT_NEAR(r.chi2, ref.chi2, 1e-10);
  EXPECT_EQ(r.dof, 3u);
  // the analysis fit reports unscaled errors; ours are scaled only when chi2/dof > 1
  const double f = r.se_scaled ? std::sqrt(r.chi2_per_dof()) : 1.0;
  EXPECT_EQ(r.se_scaled, ref.chi2 / 3.0 > 1.0);
  EXPECT_NEAR(r.se[0], f * ref.se_intercept, 1e-12);
  EXPECT_NEAR(r.se[1], f * ref.se_slope, 1e-12);
}

TEST(LeastSquares, ScatterLargerThanTheStatedSeScalesTheErrors) {
  // y = 2 x, true noise 0.3, stated se 0.1: chi2/dof ~ 9, errors scaled by ~3
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n01;
  const int n = 400;
  Eigen::MatrixXd X(n, 1);
  Eigen::VectorXd y(n), se = Eigen::VectorXd::Constant(n, 0.1);
  for (int i = 0; i < n; ++i) {
    X(i, 0) = 1.0 + i % 10;
    y[i] = 2.0 * X(i, 0) + 0.3 * n01(rng);
  }
  const auto r = weighted_linear_least_squares(X, y, se);
  ASSERT_TRUE(r.determined);
  EXPECT_TRUE(r.se_scaled);
  EXPECT_NEAR(r.chi2_per_dof(), 9.0, 1.5);
  const double unscaled = 0.1 / std::sqrt(X.col(0).squaredNorm());
  EXPECT_NEAR(r.se[0], unscaled * std::sqrt(r.chi2_per_dof()), 1e-12);
  EXPECT_NEAR(r.value[0], 2.0, 4.0 * r.se[0]);
}

TEST(LeastSquares, SingularDesignAndTooFewPointsAreNotDetermined) {
  Eigen::MatrixXd X(4, 2);
  X << 1, 2, 1, 2, 1, 2, 1, 2;  // second column = 2 x first
  const Eigen::VectorXd y = Eigen::VectorXd::Ones(4), se = Eigen::VectorXd::Ones(4);
  const auto r = weighted_linear_least_squares(X, y, se);
  EXPECT_FALSE(r.determined);
  EXPECT_NE(r.reason.find("singular normal matrix"), std::string::npos) << r.reason;

  Eigen::MatrixXd X2(2, 1);
  X2 << 1, 2;
  const auto r2 = weighted_linear_least_squares(X2, Eigen::Vector2d(1, 2), Eigen::Vector2d(1, 1));
  EXPECT_FALSE(r2.determined);
  EXPECT_EQ(r2.reason, "too few bins: 2 usable, 3 needed for 1 parameter");
  EXPECT_TRUE(std::isnan(r2.value[0]));
}

TEST(LevenbergMarquardt, RecoversAnExponentialDecayWithinItsErrors) {
  // y = A exp(-k x), A = 3, k = 0.7; 5 % noise, start far away (A = 1, k = 2)
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n01;
  const int n = 60;
  Eigen::VectorXd x(n), y(n), se(n);
  for (int i = 0; i < n; ++i) {
    x[i] = 0.1 * i;
    const double v = 3.0 * std::exp(-0.7 * x[i]);
    se[i] = 0.05 * v;
    y[i] = v + se[i] * n01(rng);
  }
  auto model = [&](const Eigen::VectorXd& th, Eigen::VectorXd& f) {
    f = th[0] * (-th[1] * x.array()).exp();
    return true;
  };
  const auto r = levenberg_marquardt(model, y, se, Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(1.0, 1.0));
  ASSERT_TRUE(r.determined) << r.reason;
  EXPECT_NEAR(r.value[0], 3.0, 3.0 * r.se[0]);
  EXPECT_NEAR(r.value[1], 0.7, 3.0 * r.se[1]);
  EXPECT_LT(r.se[1], 0.05);
  EXPECT_GT(r.iterations, 2);
  EXPECT_NEAR(r.chi2_per_dof(), 1.0, 0.5);
}

TEST(LevenbergMarquardt, AgreesWithTheLinearSolverOnALinearModel) {
  Eigen::MatrixXd X(6, 2);
  Eigen::VectorXd y(6), se(6);
  for (int i = 0; i < 6; ++i) {
    X(i, 0) = 1.0;
    X(i, 1) = i * i;
    y[i] = 0.5 + 0.25 * i * i + (i % 2 ? 0.03 : -0.02);
    se[i] = 0.02 + 0.01 * i;
  }
  const auto lin = weighted_linear_least_squares(X, y, se);
  auto model = [&](const Eigen::VectorXd& th, Eigen::VectorXd& f) {
    f = X * th;
    return true;
  };
  const auto nl = levenberg_marquardt(model, y, se, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1));
  ASSERT_TRUE(lin.determined && nl.determined);
  EXPECT_NEAR(nl.value[0], lin.value[0], 1e-8);
  EXPECT_NEAR(nl.value[1], lin.value[1], 1e-8);
  EXPECT_NEAR(nl.se[0], lin.se[0], 1e-6 * lin.se[0]);
  EXPECT_NEAR(nl.se[1], lin.se[1], 1e-6 * lin.se[1]);
}

TEST(LevenbergMarquardt, AParameterTheDataDoNotSeeIsNotDetermined) {
  Eigen::VectorXd y(5), se = Eigen::VectorXd::Ones(5);
  y << 1, 2, 3, 4, 5;
  auto model = [](const Eigen::VectorXd& th, Eigen::VectorXd& f) {
    for (int i = 0; i < 5; ++i) f[i] = th[0] * (i + 1);  // th[1] never enters
    return true;
  };
  const auto r = levenberg_marquardt(model, y, se, Eigen::Vector2d(0.5, 1.0), Eigen::Vector2d(1, 1));
  EXPECT_FALSE(r.determined);
  EXPECT_NE(r.reason.find("singular normal matrix"), std::string::npos) << r.reason;
}
