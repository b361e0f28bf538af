#pragma once
// Lambert W function, principal branch W0: the w >= -1 solving w exp(w) = x, x >= -1/e.
// Used by the fluidity correction of the cohesive shear stress, eq. (3.29)/(3.32).

namespace cgcm::closures {

// Accurate W0(x) for x >= -1/e (relative error < 1e-15 on [0, 1e12] in the tests):
// a series near 0 and near the branch point, elsewhere an asymptotic start polished by
// Fritsch's iteration (quartically convergent; 1-2 iterations suffice).
// W0(0) = 0, W0(inf) = inf. Throws std::domain_error for x < -1/e or NaN.
[[nodiscard]] double lambert_w0(double x);

// W0(x)/x = exp(-W0(x)), exact to round-off and stable as x -> 0 (limit 1).
[[nodiscard]] double lambert_w0_over_x(double x);

// The approximation of Winitzki (2003) as the paper quotes it (§3.2.2, read per errata #4):
//   W ~ (2L - ln(1 + 0.9294 ln(1 + 0.5106 y)) - 1.213) / (1 + 1/(2L + 4.688)),
//   L = ln(1 + 0.8842 y), y = sqrt(2 e x + 2).
// At most 0.73 % off for x >= 1, but W(0) ~ 3e-4: not usable as x -> 0. Kept so the
// paper's evaluation can be reproduced and compared; the closures use lambert_w0.
[[nodiscard]] double lambert_w0_winitzki(double x) noexcept;

}  // namespace cgcm::closures
