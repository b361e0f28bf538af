#pragma once
// Student's t distribution: the two-sided quantile used for confidence intervals of
// least-squares coefficients with few degrees of freedom. Boost.Math's students_t
// (boost/math/distributions/students_t.hpp, header-only, Debian libboost-dev).
#include <cstddef>

namespace cgcm::fit {

// P(|t| > t0) for t with dof > 0 degrees of freedom.
[[nodiscard]] double student_t_two_sided_p(double t0, double dof);

// t such that P(|t_dof| <= t) = level (e.g. 0.95: 12.706 for dof = 1, 1.960 as dof -> inf).
// dof >= 1; level in (0, 1); std::invalid_argument otherwise.
[[nodiscard]] double student_t_quantile_two_sided(double level, double dof);

}  // namespace cgcm::fit
