#include "figures/fit/students_t.hpp"

#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <stdexcept>

namespace cgcm::fit {

double student_t_two_sided_p(double t0, double dof) {
  if (!(dof > 0.0)) throw std::invalid_argument("student_t_two_sided_p: dof must be > 0");
  const boost::math::students_t t(dof);
  return 2.0 * boost::math::cdf(boost::math::complement(t, std::abs(t0)));
}

double student_t_quantile_two_sided(double level, double dof) {
  if (!(level > 0.0 && level < 1.0)) throw std::invalid_argument("student_t_quantile_two_sided: level must be in (0, 1)");
  if (!(dof >= 1.0)) throw std::invalid_argument("student_t_quantile_two_sided: dof must be >= 1");
  // upper tail (1 - level)/2, through the complement so that a level near 1 keeps its digits
  const boost::math::students_t t(dof);
  return boost::math::quantile(boost::math::complement(t, 0.5 * (1.0 - level)));
}

}  // namespace cgcm::fit
