#pragma once
// Bracketed scalar root finding shared by the physics solvers (terminal velocity,
// modified-cohesion parameters of eqs. 2.11-2.12): Boost.Math's TOMS 748 (Alefeld, Potra
// & Shi 1995; boost/math/tools/toms748_solve.hpp, header-only, Debian libboost-dev). It
// converges whenever [a, b] brackets a sign change of a continuous f and never leaves the
// bracket; this wrapper adds the checks and messages the callers rely on.

#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace cgcm::physics {

// Thrown when a root finder is given no sign change, meets a non-finite f or does not converge.
class RootFindingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RootTolerance {
  double x_abs = 0.0;                                   // absolute tolerance on x
  double x_rel = 4.0 * std::numeric_limits<double>::epsilon();  // relative to |x|
  int max_iterations = 200;
};

// Root of f in [a, b] (either order) with f(a), f(b) of opposite sign (or one of them zero).
// Iterates until the bracket is at most 4 (x_rel |x| + x_abs / 2) wide and returns the end with
// the smaller |f| (or a point where f is exactly 0).
template <class F>
[[nodiscard]] double bracketed_root(F&& f, double a, double b, const RootTolerance& tol = {},
                                    const char* what = "bracketed_root") {
  if (b < a) std::swap(a, b);
  const double fa = f(a);
  const double fb = f(b);
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  if (!(std::isfinite(fa) && std::isfinite(fb)) || (fa > 0.0) == (fb > 0.0)) {
    throw RootFindingError(std::string(what) + ": no sign change on [" + std::to_string(a) + ", " +
                           std::to_string(b) + "] (f = " + std::to_string(fa) + ", " +
                           std::to_string(fb) + ")");
  }
  auto checked = [&](double x) {
    const double y = f(x);
    if (!std::isfinite(y)) throw RootFindingError(std::string(what) + ": f is not finite at " + std::to_string(x));
    return y;
  };
  auto narrow = [&tol](double lo, double hi) {
    return hi - lo <= 4.0 * tol.x_rel * std::min(std::abs(lo), std::abs(hi)) + 2.0 * tol.x_abs;
  };
  std::uintmax_t iterations = static_cast<std::uintmax_t>(tol.max_iterations);
  const auto [lo, hi] = boost::math::tools::toms748_solve(checked, a, b, fa, fb, narrow, iterations);
  if (lo == hi) return lo;
  if (iterations >= static_cast<std::uintmax_t>(tol.max_iterations) && !narrow(lo, hi)) {
    throw RootFindingError(std::string(what) + ": no convergence in " + std::to_string(tol.max_iterations) +
                           " iterations");
  }
  return std::abs(checked(lo)) <= std::abs(checked(hi)) ? lo : hi;
}

}  // namespace cgcm::physics
