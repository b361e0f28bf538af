#include "figures/fit/regimes.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <stdexcept>

namespace cgcm::fit {

std::vector<Branch> active_branches(std::span<const double> f, std::span<const double> h, double a, double b) {
  if (f.size() != h.size()) throw std::invalid_argument("active_branches: f and h differ in length");
  std::vector<Branch> out(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) out[i] = a * f[i] <= b * h[i] ? Branch::first : Branch::second;
  return out;
}

namespace {

constexpr double inf = HUGE_VAL;

// One-parameter weighted fit through the origin, y = c g: c = sum w y g / sum w g^2.
double origin_slope(double swyg, double swgg) { return swgg > 0.0 ? swyg / swgg : inf; }

double min_model_chi2(std::span<const double> y, std::span<const double> se, std::span<const double> f,
                      std::span<const double> h, double a, double b) {
  double c = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double m = std::min(a * f[i], b * h[i]);
    const double r = (y[i] - m) / se[i];
    c += r * r;
  }
  return c;
}

std::pair<double, double> refit(std::span<const double> y, std::span<const double> se, std::span<const double> f,
                                std::span<const double> h, const std::vector<Branch>& br) {
  double s1 = 0, q1 = 0, s2 = 0, q2 = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double w = 1.0 / (se[i] * se[i]);
    if (br[i] == Branch::first) {
      s1 += w * y[i] * f[i];
      q1 += w * f[i] * f[i];
    } else {
      s2 += w * y[i] * h[i];
      q2 += w * h[i] * h[i];
    }
  }
  return {origin_slope(s1, q1), origin_slope(s2, q2)};
}

LeastSquaresResult branch_fit(std::span<const double> y, std::span<const double> se, std::span<const double> g,
                              const std::vector<Branch>& br, Branch which, DataRequirement req) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (br[i] == which) idx.push_back(i);
  }
  Eigen::MatrixXd X(static_cast<Eigen::Index>(idx.size()), 1);
  Eigen::VectorXd yy(X.rows()), ss(X.rows());
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const auto r = static_cast<Eigen::Index>(k);
    X(r, 0) = g[idx[k]];
    yy[r] = y[idx[k]];
    ss[r] = se[idx[k]];
  }
  LeastSquaresResult res = weighted_linear_least_squares(X, yy, ss, req);
  if (idx.empty()) res.reason = "no bin in this branch";
  return res;
}

}  // namespace

MinOfTwoFit fit_min_of_two(std::span<const double> y, std::span<const double> se, std::span<const double> f,
                           std::span<const double> h, DataRequirement req, int max_iterations) {
  const std::size_t n = y.size();
  if (se.size() != n || f.size() != n || h.size() != n) throw std::invalid_argument("fit_min_of_two: lengths differ");
  for (std::size_t i = 0; i < n; ++i) {
    if (!(f[i] > 0.0) || !(h[i] > 0.0)) throw std::invalid_argument("fit_min_of_two: branch shapes must be > 0");
  }
  MinOfTwoFit out;
  // 1. split search in the order of x = f/h
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return f[i] / h[i] < f[j] / h[j]; });
  std::vector<double> pre_s(n + 1, 0.0), pre_q(n + 1, 0.0), suf_s(n + 1, 0.0), suf_q(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order[k];
    const double w = 1.0 / (se[i] * se[i]);
    pre_s[k + 1] = pre_s[k] + w * y[i] * f[i];
    pre_q[k + 1] = pre_q[k] + w * f[i] * f[i];
  }
  for (std::size_t k = n; k-- > 0;) {
    const std::size_t i = order[k];
    const double w = 1.0 / (se[i] * se[i]);
    suf_s[k] = suf_s[k + 1] + w * y[i] * h[i];
    suf_q[k] = suf_q[k + 1] + w * h[i] * h[i];
  }
  double best = inf, a = inf, b = inf;
  for (std::size_t k = 0; k <= n; ++k) {
    const double ak = origin_slope(pre_s[k], pre_q[k]), bk = origin_slope(suf_s[k], suf_q[k]);
    const double c = min_model_chi2(y, se, f, h, ak, bk);
    if (c < best) {
      best = c;
      a = ak;
      b = bk;
    }
  }
  // 2. fixed point of "each bin in its active branch"
  std::vector<Branch> br = active_branches(f, h, a, b);
  std::set<std::vector<Branch>> seen{br};
  std::vector<Branch> best_br = br;
  double best_chi2 = min_model_chi2(y, se, f, h, a, b);
  for (int it = 0; it < max_iterations; ++it) {
    std::tie(a, b) = refit(y, se, f, h, br);
    const std::vector<Branch> next = active_branches(f, h, a, b);
    const double c = min_model_chi2(y, se, f, h, a, b);
    out.iterations = it + 1;
    if (c < best_chi2) {
      best_chi2 = c;
      best_br = br;
    }
    if (next == br) {
      out.fixed_point = true;
      best_br = br;
      break;
    }
    if (!seen.insert(next).second) {
      out.note = "the assignment cycles; the assignment of lowest chi2 is kept";
      break;
    }
    br = next;
  }
  if (!out.fixed_point && out.note.empty()) out.note = "no fixed point within the iteration limit";
  out.branch = best_br;
  out.n_first = static_cast<std::size_t>(std::count(best_br.begin(), best_br.end(), Branch::first));
  out.n_second = n - out.n_first;
  out.first = branch_fit(y, se, f, best_br, Branch::first, req);
  out.second = branch_fit(y, se, h, best_br, Branch::second, req);
  const double fa = out.first.determined || out.n_first > 0 ? out.first.value[0] : inf;
  const double fb = out.second.determined || out.n_second > 0 ? out.second.value[0] : inf;
  out.chi2_min_model = min_model_chi2(y, se, f, h, std::isfinite(fa) ? fa : inf, std::isfinite(fb) ? fb : inf);
  return out;
}

}  // namespace cgcm::fit
