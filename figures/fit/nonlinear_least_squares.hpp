#pragma once
// Weighted least squares for the Table 2 fits: linear-in-parameter models solved directly,
// nonlinear ones by Levenberg-Marquardt (Eigen's MINPACK port), both with Eigen.
//
// Data y_i with standard errors se_i (weights w_i = 1/se_i^2), model f_i(theta), p parameters:
//   chi2 = sum_i w_i (y_i - f_i)^2,  dof = n - p
//   covariance C = (J^T W J)^-1, J_ij = df_i/dtheta_j at the optimum; when chi2/dof > 1 the
//   se_i understate the scatter (model error or unresolved noise) and C is multiplied by
//   chi2/dof (`se_scaled`); with chi2/dof <= 1 the stated se_i are trusted as they are.
// The normal matrix is inverted through an SVD of the whitened, column-scaled Jacobian
// (analysis::WeightedDesign, figures/analysis/least_squares.hpp, which also solves the linear
// fits); a smallest/largest singular value ratio under 1e-10 is "singular": some parameter
// combination is not constrained by the data and the fit is reported as not determined.
#include <Eigen/Dense>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>

namespace cgcm::fit {

struct LeastSquaresResult {
  bool determined = false;
  std::string reason;           // why not, when !determined
  Eigen::VectorXd value;        // the parameters (also filled, as far as known, when !determined)
  Eigen::VectorXd se;           // standard errors (scaled when se_scaled)
  Eigen::MatrixXd covariance;   // (J^T W J)^-1, times chi2/dof when se_scaled
  double chi2 = std::numeric_limits<double>::quiet_NaN();
  std::size_t n = 0, dof = 0;
  bool se_scaled = false;
  int iterations = 0;           // Levenberg-Marquardt iterations = Jacobian evaluations (0 for linear fits)
  [[nodiscard]] double chi2_per_dof() const noexcept {
    return dof > 0 ? chi2 / static_cast<double>(dof) : std::numeric_limits<double>::quiet_NaN();
  }
};

// Minimum number of data points for p parameters: max(p + 1, min_points).
struct DataRequirement {
  std::size_t min_points = 3;
};

// y = X theta, weighted by 1/se^2. X is n x p.
[[nodiscard]] LeastSquaresResult weighted_linear_least_squares(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                                               const Eigen::VectorXd& se, DataRequirement req = {});

// Model: fills `prediction` (size n) for parameters theta; returns false where theta is outside
// the model's domain (e.g. phi_c at or below a bin's phi), which rejects the step.
using ModelFunction = std::function<bool(const Eigen::VectorXd& theta, Eigen::VectorXd& prediction)>;

// Eigen's MINPACK port (unsupported/Eigen/NonLinearOptimization, lmder): trust-region
// Levenberg-Marquardt with the parameters scaled by the Jacobian's column norms.
struct LevenbergMarquardtOptions {
  double ftol = 1e-14;        // relative reduction of chi2 (actual and predicted) below this: converged
  double xtol = 1e-14;        // trust region below this relative to the scaled |theta|: converged
  int max_evaluations = 4000; // model evaluations, Jacobians not counted
  DataRequirement req;
};

// Starting point `start`, typical magnitude `scale` of each parameter (finite-difference step
// 1e-6 max(|theta_j|, scale_j), central differences, one-sided at a domain edge).
[[nodiscard]] LeastSquaresResult levenberg_marquardt(const ModelFunction& model, const Eigen::VectorXd& y,
                                                     const Eigen::VectorXd& se, const Eigen::VectorXd& start,
                                                     const Eigen::VectorXd& scale,
                                                     const LevenbergMarquardtOptions& options = {});

// Covariance, se, chi2 and dof from the (unwhitened) Jacobian J at theta and the residuals
// y - f: the common tail of both solvers. Sets determined = false with a reason if singular.
void finish_least_squares(const Eigen::MatrixXd& J, const Eigen::VectorXd& residual, const Eigen::VectorXd& se,
                          LeastSquaresResult& r);

}  // namespace cgcm::fit
