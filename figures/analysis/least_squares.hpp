#pragma once
// Straight-line least squares y = a + b x (used for mu_b, section 3.1.2, and J_0/J_u,
// section 3.1.4). With weights w_i = 1/sigma_i^2 and
//   S = sum w, Sx = sum w x, Sy = sum w y, Sxx = sum w x^2, Sxy = sum w x y, D = S Sxx - Sx^2:
//   b = (S Sxy - Sx Sy) / D,  a = (Sxx Sy - Sx Sxy) / D,
//   var b = S / D,  var a = Sxx / D,  cov(a, b) = -Sx / D          (errors sigma_i taken as known)
//   chi2 = sum w (y - a - b x)^2, dof = n - 2.
// When a sigma_i is missing (NaN, zero: a bin seen in one snapshot only), all points get
// w = 1 (ordinary least squares) and the variances are scaled by s^2 = chi2 / dof (NaN when
// dof = 0); `weighted` says which was done.
#include <cstddef>
#include <span>

namespace cgcm::analysis {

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
