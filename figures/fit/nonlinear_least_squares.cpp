#include "figures/fit/nonlinear_least_squares.hpp"

#include "figures/analysis/least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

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

LeastSquaresResult levenberg_marquardt(const ModelFunction& model, const Eigen::VectorXd& y, const Eigen::VectorXd& se,
                                       const Eigen::VectorXd& start, const Eigen::VectorXd& scale,
                                       const LevenbergMarquardtOptions& options) {
  LeastSquaresResult r;
  const auto n = static_cast<std::size_t>(y.size()), p = static_cast<std::size_t>(start.size());
  r.n = n;
  r.value = start;
  if (!enough_points(n, p, options.req, r)) return r;
  Eigen::VectorXd theta = start, f(y.size());
  if (!model(theta, f) || !f.allFinite()) {
    r.reason = "the model is undefined at the starting point";
    return r;
  }
  const Eigen::VectorXd w = se.array().square().inverse();
  auto chi2_of = [&](const Eigen::VectorXd& pred) { return ((y - pred).array().square() * w.array()).sum(); };
  double chi2 = chi2_of(f);
  double lambda = options.lambda0;
  Eigen::MatrixXd J;
  bool converged = false;
  int it = 0;
  for (; it < options.max_iterations && !converged; ++it) {
    if (!jacobian(model, theta, scale, f, J)) {
      r.reason = "the model is undefined on both sides of the current point (no derivative)";
      r.value = theta;
      return r;
    }
    const Eigen::MatrixXd JtW = J.transpose() * w.asDiagonal();
    const Eigen::MatrixXd A = JtW * J;
    const Eigen::VectorXd g = JtW * (y - f);
    Eigen::VectorXd D = A.diagonal();
    for (Eigen::Index j = 0; j < D.size(); ++j) D[j] = std::max(D[j], 1e-30 * (D.maxCoeff() + 1e-300));
    bool accepted = false;
    while (lambda < 1e16) {
      Eigen::MatrixXd M = A;
      M.diagonal() += lambda * D;
      const Eigen::VectorXd step = M.ldlt().solve(g);
      Eigen::VectorXd trial = theta + step, ft(y.size());
      if (step.allFinite() && model(trial, ft) && ft.allFinite()) {
        const double c = chi2_of(ft);
        if (c <= chi2) {
          const double drop = chi2 - c;
          bool small_step = true;
          for (Eigen::Index j = 0; j < step.size(); ++j) {
            small_step = small_step && std::abs(step[j]) <= options.relative_tolerance * 1e4 * (std::abs(theta[j]) + scale[j]);
          }
          theta = trial;
          f = ft;
          chi2 = c;
          lambda = std::max(lambda / 10.0, 1e-12);
          accepted = true;
          if (drop <= options.relative_tolerance * (chi2 + 1e-300) || small_step) converged = true;
          break;
        }
      }
      lambda *= 10.0;
    }
    if (!accepted) converged = true;  // no descent direction left at any damping: a minimum
  }
  r.iterations = it;
  r.value = theta;
  if (!converged) {
    r.reason = fmt::format("Levenberg-Marquardt did not converge in {} iterations", options.max_iterations);
    return r;
  }
  if (!jacobian(model, theta, scale, f, J)) {
    r.reason = "the model is undefined on both sides of the optimum (no derivative)";
    return r;
  }
  finish_least_squares(J, y - f, se, r);
  return r;
}

}  // namespace cgcm::fit
