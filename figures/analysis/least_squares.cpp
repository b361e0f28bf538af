#include "figures/analysis/least_squares.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>

namespace cgcm::analysis {

WeightedDesign::WeightedDesign(const Eigen::MatrixXd& X, const Eigen::VectorXd& se, double min_singular_ratio)
    : se_(se) {
  Eigen::MatrixXd A = se.cwiseInverse().asDiagonal() * X;
  col_scale_ = A.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < col_scale_.size(); ++j) {
    if (!(col_scale_[j] > 0.0) || !std::isfinite(col_scale_[j])) {
      reason_ = fmt::format("singular normal matrix: the data do not depend on parameter {} (zero column)", j + 1);
      return;
    }
    A.col(j) /= col_scale_[j];
  }
  svd_.compute(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& s = svd_.singularValues();
  if (!(s[s.size() - 1] > min_singular_ratio * s[0])) {
    reason_ = fmt::format("singular normal matrix (singular value ratio {:.2g} < {:g}): a combination of the "
                          "parameters is not constrained by the data",
                          s[s.size() - 1] / s[0], min_singular_ratio);
  }
}

Eigen::VectorXd WeightedDesign::solve(const Eigen::VectorXd& y) const {
  return col_scale_.cwiseInverse().asDiagonal() * svd_.solve(y.cwiseQuotient(se_));
}

Eigen::MatrixXd WeightedDesign::covariance() const {
  const Eigen::VectorXd inv_s2 = svd_.singularValues().array().square().inverse();
  const Eigen::MatrixXd V = col_scale_.cwiseInverse().asDiagonal() * svd_.matrixV();
  return V * inv_s2.asDiagonal() * V.transpose();
}

LinearFit fit_line(std::span<const double> x, std::span<const double> y, std::span<const double> sigma) {
  if (x.size() != y.size() || (!sigma.empty() && sigma.size() != x.size())) {
    throw std::invalid_argument("fit_line: x, y and sigma differ in length");
  }
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  LinearFit fit;
  fit.n = x.size();
  fit.dof = fit.n >= 2 ? fit.n - 2 : 0;
  bool weighted = !sigma.empty();
  for (double s : sigma) {
    if (!(std::isfinite(s) && s > 0.0)) weighted = false;
  }
  fit.weighted = weighted;
  fit.intercept = fit.slope = fit.se_intercept = fit.se_slope = fit.cov = fit.chi2 = nan;
  if (fit.n < 2) return fit;
  const auto n = static_cast<Eigen::Index>(fit.n);
  Eigen::MatrixXd X(n, 2);
  Eigen::VectorXd yy(n), se(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    X(i, 0) = 1.0;
    X(i, 1) = x[k];
    yy[i] = y[k];
    se[i] = weighted ? sigma[k] : 1.0;
  }
  const WeightedDesign design(X, se, 0.0);
  if (!design.ok()) return fit;
  const Eigen::VectorXd& s = design.singular_values();
  if (!(s[0] * s[0] * s[1] * s[1] > 1e-14)) return fit;  // (S Sxx - Sx^2) / (S Sxx), see the header
  const Eigen::VectorXd theta = design.solve(yy);
  fit.ok = true;
  fit.intercept = theta[0];
  fit.slope = theta[1];
  fit.chi2 = (yy - X * theta).cwiseQuotient(se).squaredNorm();
  const double scale = weighted ? 1.0 : (fit.dof > 0 ? fit.chi2 / static_cast<double>(fit.dof) : nan);
  const Eigen::Matrix2d C = scale * design.covariance();
  fit.se_intercept = std::sqrt(C(0, 0));
  fit.se_slope = std::sqrt(C(1, 1));
  fit.cov = C(0, 1);
  return fit;
}

}  // namespace cgcm::analysis
