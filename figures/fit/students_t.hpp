#pragma once
// Student's t distribution: the two-sided quantile used for confidence intervals of
// least-squares coefficients with few degrees of freedom.
#include <cstddef>

namespace cgcm::fit {

// Regularised incomplete beta function I_x(a, b), a, b > 0, 0 <= x <= 1 (continued fraction,
// modified Lentz; relative accuracy ~1e-14).
[[nodiscard]] double regularised_incomplete_beta(double a, double b, double x);

// P(|t| > t0) for t with dof degrees of freedom: I_{dof/(dof + t0^2)}(dof/2, 1/2).
[[nodiscard]] double student_t_two_sided_p(double t0, double dof);

// t such that P(|t_dof| <= t) = level (e.g. 0.95: 12.706 for dof = 1, 1.960 as dof -> inf).
// dof >= 1; level in (0, 1). Bisection on student_t_two_sided_p to 1e-12 relative.
[[nodiscard]] double student_t_quantile_two_sided(double level, double dof);

}  // namespace cgcm::fit
