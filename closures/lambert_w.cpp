#include "closures/lambert_w.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace cgcm::closures {

namespace {

constexpr double inv_e = 1.0 / std::numbers::e;

// Starting value: branch-point series, Taylor series, or asymptotic expansion.
double initial_guess(double x) {
  if (x < -0.25) {
    // Series in p = sqrt(2 (e x + 1)) about the branch point x = -1/e.
    const double p = std::sqrt(2.0 * (std::numbers::e * x + 1.0));
    return -1.0 + p * (1.0 + p * (-1.0 / 3.0 + p * (11.0 / 72.0)));
  }
  if (x < 3.0) {
    // W ~ ln(1 + x) (1 - ln(1 + ln(1 + x)) / (2 + ln(1 + x))): within 5 % on (-0.25, 3).
    const double l = std::log1p(x);
    return l * (1.0 - std::log1p(l) / (2.0 + l));
  }
  const double l1 = std::log(x);
  const double l2 = std::log(l1);
  return l1 - l2 + l2 / l1;  // de Bruijn's asymptotic expansion
}

}  // namespace

double lambert_w0(double x) {
  if (std::isnan(x) || x < -inv_e) {
    throw std::domain_error("lambert_w0: argument " + std::to_string(x) +
                            " outside the principal branch domain [-1/e, inf)");
  }
  if (x == 0.0) return 0.0;
  if (std::isinf(x)) return x;
  if (std::abs(x) < 1e-6) {
    // W = x - x^2 + 3/2 x^3 - 8/3 x^4 + ...; truncation error < 3e-24 relative.
    return x * (1.0 + x * (-1.0 + x * 1.5));
  }
  if (x == -inv_e) return -1.0;
  double w = initial_guess(x);
  if (x < 0.0) {
    // Halley's iteration on f(w) = w e^w - x; near the branch point W is ill-conditioned
    // (dW/dx -> inf), so the attainable accuracy there is ~sqrt(eps) in absolute terms.
    for (int it = 0; it < 20; ++it) {
      const double ew = std::exp(w);
      const double f = w * ew - x;
      const double wp1 = w + 1.0;
      if (wp1 <= 0.0) break;
      const double dw = f / (ew * wp1 - (w + 2.0) * f / (2.0 * wp1));
      w -= dw;
      if (std::abs(dw) <= 4.0 * std::numeric_limits<double>::epsilon() * std::abs(w)) break;
    }
    return w < -1.0 ? -1.0 : w;
  }
  // Fritsch, Shafer & Crowley (1973) iteration: w <- w (1 + eps).
  for (int it = 0; it < 6; ++it) {
    const double z = std::log(x / w) - w;
    const double q = 2.0 * (1.0 + w) * (1.0 + w + 2.0 * z / 3.0);
    const double eps = z / (1.0 + w) * (q - z) / (q - 2.0 * z);
    w *= 1.0 + eps;
    if (std::abs(eps) < 2.0 * std::numeric_limits<double>::epsilon()) break;
  }
  return w;
}

double lambert_w0_over_x(double x) {
  if (x == 0.0) return 1.0;
  return std::exp(-lambert_w0(x));
}

double lambert_w0_winitzki(double x) noexcept {
  const double y = std::sqrt(2.0 * std::numbers::e * x + 2.0);
  const double L = std::log(1.0 + 0.8842 * y);
  return (2.0 * L - std::log(1.0 + 0.9294 * std::log(1.0 + 0.5106 * y)) - 1.213) /
         (1.0 + 1.0 / (2.0 * L + 4.688));
}

}  // namespace cgcm::closures
