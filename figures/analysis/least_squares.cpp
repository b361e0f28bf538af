#include "figures/analysis/least_squares.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace cgcm::analysis {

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
  double S = 0, Sx = 0, Sy = 0, Sxx = 0, Sxy = 0;
  for (std::size_t i = 0; i < fit.n; ++i) {
    const double w = weighted ? 1.0 / (sigma[i] * sigma[i]) : 1.0;
    S += w;
    Sx += w * x[i];
    Sy += w * y[i];
    Sxx += w * x[i] * x[i];
    Sxy += w * x[i] * y[i];
  }
  const double D = S * Sxx - Sx * Sx;
  if (fit.n < 2 || !(D > 0.0) || !(D > 1e-14 * S * Sxx)) {
    fit.intercept = fit.slope = fit.se_intercept = fit.se_slope = fit.cov = fit.chi2 = nan;
    return fit;
  }
  fit.ok = true;
  fit.slope = (S * Sxy - Sx * Sy) / D;
  fit.intercept = (Sxx * Sy - Sx * Sxy) / D;
  double chi2 = 0.0;
  for (std::size_t i = 0; i < fit.n; ++i) {
    const double w = weighted ? 1.0 / (sigma[i] * sigma[i]) : 1.0;
    const double r = y[i] - fit.intercept - fit.slope * x[i];
    chi2 += w * r * r;
  }
  fit.chi2 = chi2;
  const double scale = weighted ? 1.0 : (fit.dof > 0 ? chi2 / static_cast<double>(fit.dof) : nan);
  fit.se_slope = std::sqrt(scale * S / D);
  fit.se_intercept = std::sqrt(scale * Sxx / D);
  fit.cov = -scale * Sx / D;
  return fit;
}

}  // namespace cgcm::analysis
