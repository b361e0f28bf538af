// FFT-preconditioned CG for -div(c grad p) = b (pressure_solver.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "solver/gas/pressure_solver.hpp"
#include "tests/gas/random_fields.hpp"

namespace cgcm::gas {
namespace {

FaceField smooth_coefficient(const Grid& g, double cmin, double cmax) {
  FaceField c = make_face_field(g);
  const double two_pi = 2.0 * std::numbers::pi;
  for (int d = 0; d < 3; ++d)
    for (int k = 0; k < g.n(2); ++k)
      for (int j = 0; j < g.n(1); ++j)
        for (int i = 0; i < g.n(0); ++i) {
          const Vec3 x = g.node(d, i, j, k);
          const double s = std::sin(two_pi * x[0] / g.length(0)) * std::cos(two_pi * x[1] / g.length(1)) *
                           std::sin(two_pi * x[2] / g.length(2) + 0.3);
          c[static_cast<std::size_t>(d)][g.index(i, j, k)] = cmin + (cmax - cmin) * 0.5 * (1.0 + s);
        }
  return c;
}

using testing::random_zero_mean;

double rel_err(const std::vector<double>& a, const std::vector<double>& b) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    num += (a[i] - b[i]) * (a[i] - b[i]);
    den += b[i] * b[i];
  }
  return std::sqrt(num / den);
}

// Constant coefficient: the preconditioner is the exact inverse, one iteration suffices.
TEST(GasPressureSolver, ConstantCoefficientSolvedInOneIteration) {
  const Grid g(16, 8, 12, 0.01);
  PressureSolver s(g, {1e-12, 0.0, 50});
  const FaceField c = make_face_field(g, 2.5);
  const auto p_exact = random_zero_mean(g.cells(), 1);
  std::vector<double> b(g.cells()), p(g.cells(), 0.0);
  s.apply(c, p_exact, b);
  const auto st = s.solve(c, b, p);
  EXPECT_LE(st.iterations, 1);
  EXPECT_LT(rel_err(p, p_exact), 1e-10);
}

// Variable coefficient with contrast kappa = cmax/cmin: CG's bound for the relative
// residual gives at most ceil(sqrt(kappa)/2 ln(2/tol)) iterations, independent of N.
TEST(GasPressureSolver, VariableCoefficientIterationsBoundedIndependentOfGrid) {
  const double tol = 1e-10, cmin = 0.2, cmax = 1.0;
  const double bound = std::ceil(0.5 * std::sqrt(cmax / cmin) * std::log(2.0 / tol));
  std::vector<int> iters;
  for (int n : {8, 16, 32}) {
    const Grid g(n, n, n, 1.0 / n);
    PressureSolver s(g, {tol, 0.0, 500});
    const FaceField c = smooth_coefficient(g, cmin, cmax);
    const auto p_exact = random_zero_mean(g.cells(), 2);
    std::vector<double> b(g.cells()), p(g.cells(), 0.0), lp(g.cells());
    s.apply(c, p_exact, b);
    const auto st = s.solve(c, b, p);
    iters.push_back(st.iterations);
    EXPECT_LE(st.iterations, bound) << "n = " << n;
    // the returned residual is the true one
    s.apply(c, p, lp);
    double r2 = 0, b2 = 0;
    for (std::size_t i = 0; i < g.cells(); ++i) {
      r2 += (b[i] - lp[i]) * (b[i] - lp[i]);
      b2 += b[i] * b[i];
    }
    EXPECT_LE(std::sqrt(r2), tol * std::sqrt(b2) * (1 + 1e-6));
    EXPECT_LT(rel_err(p, p_exact), 1e-7);
  }
  // flat under refinement: at most a few more iterations on 8x the cells
  EXPECT_LE(iters[2], iters[0] + 4);
}

// A right-hand side with a non-zero mean is projected (the periodic problem has no other
// solution) and the answer has zero mean.
TEST(GasPressureSolver, RemovesMeanOfRhs) {
  const Grid g(8, 8, 8, 0.1);
  PressureSolver s(g, {1e-12, 0.0, 200});
  const FaceField c = smooth_coefficient(g, 0.5, 1.0);
  const auto p_exact = random_zero_mean(g.cells(), 5);
  std::vector<double> b(g.cells()), p(g.cells(), 3.0);
  s.apply(c, p_exact, b);
  for (double& v : b) v += 7.0;
  s.solve(c, b, p);
  double m = 0;
  for (double v : p) m += v;
  EXPECT_NEAR(m / static_cast<double>(g.cells()), 0.0, 1e-12);
  EXPECT_LT(rel_err(p, p_exact), 1e-9);
}

TEST(GasPressureSolver, RejectsNonPositiveCoefficient) {
  const Grid g(4, 4, 4, 0.1);
  PressureSolver s(g);
  FaceField c = make_face_field(g, 1.0);
  c[1][5] = 0.0;
  std::vector<double> b(g.cells(), 0.0), p(g.cells(), 0.0);
  EXPECT_THROW(s.solve(c, b, p), std::invalid_argument);
}

}  // namespace
}  // namespace cgcm::gas
