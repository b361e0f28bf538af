#pragma once
// Bracketed scalar root finding shared by the physics solvers (terminal velocity,
// modified-cohesion parameters). Brent's method (Brent 1973, "Algorithms for
// Minimization without Derivatives", ch. 4, procedure zero): inverse quadratic /
// secant steps safeguarded by bisection, so it converges whenever [a, b] brackets
// a sign change of a continuous f, and never leaves the bracket.

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace cgcm::physics {

// Thrown when a root finder is given no sign change or does not converge.
class RootFindingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RootTolerance {
  double x_abs = 0.0;                                   // absolute tolerance on x
  double x_rel = 4.0 * std::numeric_limits<double>::epsilon();  // relative to |x|
  int max_iterations = 200;
};

// Root of f in [a, b] with f(a), f(b) of opposite sign (or one of them zero).
// Returns x with |x - x*| <= 2 (x_rel |x| + x_abs) (or a point where f is exactly 0).
template <class F>
[[nodiscard]] double brent_root(F&& f, double a, double b, const RootTolerance& tol = {},
                                const char* what = "brent_root") {
  double fa = f(a);
  double fb = f(b);
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  if (!(std::isfinite(fa) && std::isfinite(fb)) || (fa > 0.0) == (fb > 0.0)) {
    throw RootFindingError(std::string(what) + ": no sign change on [" + std::to_string(a) + ", " +
                           std::to_string(b) + "] (f = " + std::to_string(fa) + ", " +
                           std::to_string(fb) + ")");
  }
  double c = a;
  double fc = fa;
  double d = b - a;
  double e = d;
  for (int it = 0; it < tol.max_iterations; ++it) {
    if ((fb > 0.0) == (fc > 0.0)) {  // keep the root between b and c
      c = a;
      fc = fa;
      d = b - a;
      e = d;
    }
    if (std::abs(fc) < std::abs(fb)) {  // b is the best estimate
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double t = 2.0 * tol.x_rel * std::abs(b) + tol.x_abs;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= t || fb == 0.0) return b;
    if (std::abs(e) >= t && std::abs(fa) > std::abs(fb)) {
      double p = 0.0;
      double q = 0.0;
      const double s = fb / fa;
      if (a == c) {  // secant
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {  // inverse quadratic interpolation
        const double qq = fa / fc;
        const double r = fb / fc;
        p = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0));
        q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) {
        q = -q;
      } else {
        p = -p;
      }
      if (2.0 * p < 3.0 * m * q - std::abs(t * q) && p < std::abs(0.5 * e * q)) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += (std::abs(d) > t) ? d : (m > 0.0 ? t : -t);
    fb = f(b);
    if (!std::isfinite(fb)) throw RootFindingError(std::string(what) + ": f is not finite at " + std::to_string(b));
  }
  throw RootFindingError(std::string(what) + ": no convergence in " + std::to_string(tol.max_iterations) +
                         " iterations");
}

}  // namespace cgcm::physics
