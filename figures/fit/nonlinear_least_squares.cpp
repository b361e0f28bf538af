#include "figures/fit/nonlinear_least_squares.hpp"

#include "figures/analysis/least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <unsupported/Eigen/NonLinearOptimization>

namespace cgcm::fit {

namespace {

constexpr double singular_ratio = 1e-10;

bool enough_points(std::size_t n, std::size_t p, const DataRequirement& req, LeastSquaresResult& r) {
  const std::size_t need = std::max(p + 1, req.min_points);
  if (n < need) {
    r.determined = false;
    r.reason = fmt::format("too few bins: {} usable, {} needed for {} parameter{}", n, need, p, p == 1 ? "" : "s");
    return false;
  }
  return true;
}

}  // namespace

void finish_least_squares(const Eigen::MatrixXd& J, const Eigen::VectorXd& residual, const Eigen::VectorXd& se,
                          LeastSquaresResult& r) {
  const auto n = static_cast<std::size_t>(J.rows()), p = static_cast<std::size_t>(J.cols());
  r.n = n;
  r.dof = n > p ? n - p : 0;
  r.chi2 = residual.cwiseQuotient(se).squaredNorm();
  const analysis::WeightedDesign design(J, se, singular_ratio);
  if (!design.ok()) {
    r.determined = false;
    r.reason = design.reason();
    return;
  }
  r.covariance = design.covariance();
  if (r.dof > 0 && r.chi2_per_dof() > 1.0) {
    r.covariance *= r.chi2_per_dof();
    r.se_scaled = true;
  }
  r.se = r.covariance.diagonal().cwiseSqrt();
  r.determined = true;
  r.reason.clear();
}

LeastSquaresResult weighted_linear_least_squares(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                                 const Eigen::VectorXd& se, DataRequirement req) {
  LeastSquaresResult r;
  const auto n = static_cast<std::size_t>(X.rows()), p = static_cast<std::size_t>(X.cols());
  r.n = n;
  r.value = Eigen::VectorXd::Constant(X.cols(), std::numeric_limits<double>::quiet_NaN());
  if (!enough_points(n, p, req, r)) return r;
  const analysis::WeightedDesign design(X, se, singular_ratio);
  if (!design.ok()) {
    r.determined = false;
    r.reason = design.reason();
    return r;
  }
  r.value = design.solve(y);
  finish_least_squares(X, y - X * r.value, se, r);
  return r;
}

namespace {

bool jacobian(const ModelFunction& model, const Eigen::VectorXd& theta, const Eigen::VectorXd& scale,
              const Eigen::VectorXd& f0, Eigen::MatrixXd& J) {
  const Eigen::Index n = f0.size(), p = theta.size();
  J.resize(n, p);
  Eigen::VectorXd fp(n), fm(n);
  for (Eigen::Index j = 0; j < p; ++j) {
    const double h = 1e-6 * std::max(std::abs(theta[j]), scale[j]);
    Eigen::VectorXd tp = theta, tm = theta;
    tp[j] += h;
    tm[j] -= h;
    const bool okp = model(tp, fp) && fp.allFinite();
    const bool okm = model(tm, fm) && fm.allFinite();
    if (okp && okm) {
      J.col(j) = (fp - fm) / (2.0 * h);
    } else if (okp) {
      J.col(j) = (fp - f0) / h;
    } else if (okm) {
      J.col(j) = (f0 - fm) / h;
    } else {
      return false;
    }
  }
  return true;
}

}  // namespace

namespace {

// The weighted problem in the form Eigen's MINPACK port minimises, ||r(theta)||^2 with the
// whitened residual r_i = (f_i(theta) - y_i)/se_i, and its Jacobian diag(1/se) J (central
// differences, `jacobian` above).
struct WhitenedResiduals {
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };

  const ModelFunction& model;
  const Eigen::VectorXd &y, &inv_se, &scale;
  Eigen::VectorXd f;             // model at the last point df() was called for
  bool no_derivative = false;    // df() met a point with the model undefined on both sides

  [[nodiscard]] int inputs() const { return static_cast<int>(scale.size()); }
  [[nodiscard]] int values() const { return static_cast<int>(y.size()); }
  int operator()(const Eigen::VectorXd& theta, Eigen::VectorXd& r) const {
    Eigen::VectorXd pred(y.size());
    if (model(theta, pred) && pred.allFinite()) {
      r = (pred - y).cwiseProduct(inv_se);
    } else {
      // outside the model's domain: a residual far above any reachable one, so that the
      // trial step is rejected (actual reduction < 0) and the trust region shrinks
      r.setConstant(y.size(), 1e150);
    }
    return 0;
  }
  int df(const Eigen::VectorXd& theta, Eigen::MatrixXd& Jw) {
    f.resize(y.size());
    if (!model(theta, f) || !jacobian(model, theta, scale, f, Jw)) {
      no_derivative = true;
      return -1;
    }
    Jw = inv_se.asDiagonal() * Jw;
    return 0;
  }
};

}  // namespace

LeastSquaresResult levenberg_marquardt(const ModelFunction& model, const Eigen::VectorXd& y, const Eigen::VectorXd& se,
                                       const Eigen::VectorXd& start, const Eigen::VectorXd& scale,
                                       const LevenbergMarquardtOptions& options) {
  LeastSquaresResult r;
  const auto n = static_cast<std::size_t>(y.size()), p = static_cast<std::size_t>(start.size());
  r.n = n;
  r.value = start;
  if (!enough_points(n, p, options.req, r)) return r;
  Eigen::VectorXd f(y.size());
  if (!model(start, f) || !f.allFinite()) {
    r.reason = "the model is undefined at the starting point";
    return r;
  }
  const Eigen::VectorXd inv_se = se.cwiseInverse();
  WhitenedResiduals problem{model, y, inv_se, scale, {}, false};
  Eigen::LevenbergMarquardt<WhitenedResiduals> lm(problem);
  lm.parameters.ftol = options.ftol;
  lm.parameters.xtol = options.xtol;
  lm.parameters.maxfev = options.max_evaluations;
  Eigen::VectorXd theta = start;
  const auto status = lm.minimize(theta);
  r.iterations = static_cast<int>(lm.njev);
  r.value = theta;
  namespace S = Eigen::LevenbergMarquardtSpace;
  if (status == S::UserAsked && problem.no_derivative) {
    r.reason = "the model is undefined on both sides of the current point (no derivative)";
    return r;
  }
  // 1-4: the ftol / xtol / gtol tests; 6-8: no further reduction possible at machine precision
  if (status == S::TooManyFunctionEvaluation || status == S::ImproperInputParameters || status == S::UserAsked) {
    r.reason = fmt::format("Levenberg-Marquardt did not converge in {} model evaluations (MINPACK status {})",
                           lm.nfev, static_cast<int>(status));
    return r;
  }
  Eigen::MatrixXd J;
  if (!model(theta, f) || !jacobian(model, theta, scale, f, J)) {
    r.reason = "the model is undefined on both sides of the optimum (no derivative)";
    return r;
  }
  finish_least_squares(J, y - f, se, r);
  return r;
}

}  // namespace cgcm::fit
