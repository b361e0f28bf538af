#pragma once
// Weighted linear least squares, the one solver behind the straight-line fits of the analysis
// (mu_b, section 3.1.2; J_0/J_u, section 3.1.4), the figure slopes and the linear Table 2 fits
// of figures/fit (which also takes its covariances from it at a nonlinear optimum).
//
// y = X theta with weights w_i = 1/se_i^2: theta minimises chi2 = sum w (y - X theta)^2 and
// its covariance is (X^T W X)^-1 (errors se_i taken as known). Solved through the SVD (Eigen
// JacobiSVD) of the whitened design diag(1/se) X with its columns scaled to unit norm, so
// that the conditioning test below does not depend on the parameters' units.
#include <Eigen/Dense>
#include <cstddef>
#include <span>
#include <string>

namespace cgcm::analysis {

class WeightedDesign {
 public:
  // Not ok (with `reason()`) when a column is zero or not finite, or when the smallest/largest
  // singular value ratio of the scaled design is not above min_singular_ratio: some combination
  // of the parameters is not constrained by the data.
  WeightedDesign(const Eigen::MatrixXd& X, const Eigen::VectorXd& se, double min_singular_ratio);
  [[nodiscard]] bool ok() const noexcept { return reason_.empty(); }
  [[nodiscard]] const std::string& reason() const noexcept { return reason_; }
  // Singular values of the whitened, column-normalised design (descending).
  [[nodiscard]] const Eigen::VectorXd& singular_values() const noexcept { return svd_.singularValues(); }
  [[nodiscard]] Eigen::VectorXd solve(const Eigen::VectorXd& y) const;  // the weighted least-squares theta
  [[nodiscard]] Eigen::MatrixXd covariance() const;                       // (X^T W X)^-1

 private:
  Eigen::VectorXd se_, col_scale_;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  std::string reason_;
};

// Straight line y = a + b x:
//   var b, var a, cov(a, b) from (X^T W X)^-1, chi2 = sum w (y - a - b x)^2, dof = n - 2.
// When a sigma_i is missing (NaN, zero: a bin seen in one snapshot only), all points get
// w = 1 (ordinary least squares) and the variances are scaled by s^2 = chi2 / dof (NaN when
// dof = 0); `weighted` says which was done. Not ok (all NaN) for n < 2 or x (nearly) all equal:
// S Sxx - Sx^2 <= 1e-14 S Sxx in the weighted sums S = sum w, Sx = sum w x, Sxx = sum w x^2,
// which for the unit-norm columns is the product of the squared singular values.
struct LinearFit {
  double intercept = 0.0, slope = 0.0;
  double se_intercept = 0.0, se_slope = 0.0, cov = 0.0;
  double chi2 = 0.0;
  std::size_t n = 0, dof = 0;
  bool weighted = false;
  bool ok = false;  // n >= 2 and the x are not all equal
};

// sigma may be empty (ordinary least squares).
[[nodiscard]] LinearFit fit_line(std::span<const double> x, std::span<const double> y,
                                 std::span<const double> sigma = {});

}  // namespace cgcm::analysis
