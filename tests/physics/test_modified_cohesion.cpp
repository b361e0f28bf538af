// Van der Waals laws and the modified cohesion model (solver/physics/modified_cohesion.hpp).
// References: Table 1's printed s_min^S and s_o, hand limits of eq. (2.9), and an
// adaptive Simpson quadrature written here (independent of the library's closed form).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>

#include "solver/physics/modified_cohesion.hpp"

namespace cp = cgcm::physics;

namespace {
constexpr double kR = 37.5e-6;  // d = 75 um
constexpr double kSminR = 1e-9;

double simpson_rec(const std::function<double(double)>& f, double a, double b, double fa, double fm, double fb,
                   double whole, double tol, int depth) {
  const double m = 0.5 * (a + b);
  const double lm = 0.5 * (a + m);
  const double rm = 0.5 * (m + b);
  const double flm = f(lm);
  const double frm = f(rm);
  const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
  const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
  if (depth <= 0 || std::abs(left + right - whole) <= 15.0 * tol) return left + right + (left + right - whole) / 15.0;
  return simpson_rec(f, a, m, fa, flm, fm, left, 0.5 * tol, depth - 1) +
         simpson_rec(f, m, b, fm, frm, fb, right, 0.5 * tol, depth - 1);
}

// int_a^b F_vdw(A, s) ds by adaptive Simpson in t = ln s (the integrand spans many decades).
double quad_work(double A, double a, double b, double ri, double rk, double rel_tol = 1e-13) {
  const auto g = [&](double t) {
    const double s = std::exp(t);
    return cp::vdw_force(A, s, ri, rk) * s;
  };
  const double ta = std::log(a);
  const double tb = std::log(b);
  // rough magnitude for an absolute tolerance
  const double scale = std::abs(cp::vdw_force(A, a, ri, rk) * a);
  double total = 0.0;
  const int pieces = 64;
  for (int k = 0; k < pieces; ++k) {
    const double x0 = ta + (tb - ta) * k / pieces;
    const double x1 = ta + (tb - ta) * (k + 1) / pieces;
    const double f0 = g(x0);
    const double f1 = g(x1);
    const double fm = g(0.5 * (x0 + x1));
    total += simpson_rec(g, x0, x1, f0, fm, f1, (x1 - x0) / 6.0 * (f0 + 4.0 * fm + f1), rel_tol * scale / pieces, 50);
  }
  return total;
}
}  // namespace

TEST(VanDerWaals, EqualSpheresNearContactLimitIsAdOver24s2) {
  // Equal spheres: eq. (2.9) reduces to F = (A/3) 32 r^6 / (s^2 (4r + s)^2 (2r + s)^3)
  //   = A r / (12 s^2) [1 - 2 s/r + O(s^2/r^2)] = A d / (24 s^2) [1 - 4 s/d + ...].
  const double A = 1e-19;
  const double d = 2.0 * kR;
  for (double s : {1e-10, 1e-11, 1e-12}) {
    const double ratio = cp::vdw_force(A, s, kR, kR) / (A * d / (24.0 * s * s));
    EXPECT_NEAR(ratio, 1.0 - 4.0 * s / d, 1e-10) << "s = " << s;
  }
  // equal-sphere closed form at a finite gap
  const double s = 0.3 * kR;
  const double exact = A / 3.0 * 32.0 * std::pow(kR, 6) / (s * s * std::pow(4.0 * kR + s, 2) * std::pow(2.0 * kR + s, 3));
  EXPECT_NEAR(cp::vdw_force(A, s, kR, kR) / exact, 1.0, 1e-13);
}

TEST(VanDerWaals, UnequalSpheresNearContactLimit) {
  // s -> 0: F -> A r* / (6 s^2), r* = r_i r_k / (r_i + r_k) (Derjaguin).
  const double ri = 20e-6;
  const double rk = 70e-6;
  const double s = 1e-12;
  const double rstar = ri * rk / (ri + rk);
  EXPECT_NEAR(cp::vdw_force(1.0, s, ri, rk) / (rstar / (6.0 * s * s)), 1.0, 1e-6);
}

TEST(VanDerWaals, ClosedFormWorkMatchesQuadrature) {
  const double A = 1e-19;
  for (const auto& [ri, rk] : {std::pair{kR, kR}, std::pair{20e-6, 70e-6}}) {
    const double smax = cp::vdw_cutoff(ri, rk);
    for (const auto& [a, b] : {std::pair{1e-9, smax}, std::pair{9.3e-9, smax - 1.5e-7}, std::pair{1e-7, 1e-6}}) {
      const double q = quad_work(A, a, b, ri, rk);
      EXPECT_NEAR(cp::vdw_work(A, a, b, ri, rk) / q, 1.0, 1e-11) << ri << " " << rk << " [" << a << ", " << b << "]";
    }
  }
  // the potential's derivative is eq. (2.9)
  const double s = 2e-8;
  const double h = s * 1e-5;
  const double fd = (cp::vdw_potential(A, s + h, kR, kR) - cp::vdw_potential(A, s - h, kR, kR)) / (2.0 * h);
  EXPECT_NEAR(fd / cp::vdw_force(A, s, kR, kR), 1.0, 1e-8);
}

TEST(VanDerWaals, PlainModelEq2p8PlateauAndCutoff) {
  const double A = 1e-19;
  const double smax = cp::vdw_cutoff(kR, kR);
  const double plateau = cp::vdw_force(A, kSminR, kR, kR);
  EXPECT_EQ(cp::plain_vdw_force(A, 0.5 * kSminR, kR, kR, kSminR), plateau);
  EXPECT_EQ(cp::plain_vdw_force(A, -1e-8, kR, kR, kSminR), plateau);  // overlap: contact
  EXPECT_EQ(cp::plain_vdw_force(A, 5e-9, kR, kR, kSminR), cp::vdw_force(A, 5e-9, kR, kR));
  EXPECT_EQ(cp::plain_vdw_force(A, smax, kR, kR, kSminR), 0.0);
  EXPECT_EQ(cp::plain_vdw_force(A, 2.0 * smax, kR, kR, kSminR), 0.0);
  EXPECT_GT(cp::plain_vdw_force(A, smax * (1.0 - 1e-12), kR, kR, kSminR), 0.0);
}

TEST(ModifiedCohesion, Table1SminSoftAndSoAtPrintedPrecision) {
  // Table 1: Y^R = 7e10, Y^S = 1e6, s_min^R = 1e-9, d = 75 um -> 1.641e-7 m, 1.548e-7 m.
  const auto m = cp::solve_modified_cohesion({7e10, 1e6, 1e-9, kR, kR});
  EXPECT_NEAR(m.s_min_soft, 1.641e-7, 0.5e-10);
  EXPECT_NEAR(m.s_o, 1.548e-7, 0.5e-10);
  // errata #9: theta = (1e6/7e10)^(2/5) = 0.0115335
  EXPECT_NEAR(m.theta, 0.0115335, 1e-7);
  EXPECT_EQ(m.A_soft_over_A_real, m.theta);
  EXPECT_EQ(m.s_min_real, 1e-9);
  EXPECT_EQ(m.s_max, 0.5 * kR);
}

TEST(ModifiedCohesion, SolutionSatisfiesEq2p11AndEq2p12) {
  for (const auto& [ri, rk] : {std::pair{kR, kR}, std::pair{75e-6, 75e-6}, std::pair{20e-6, 70e-6}}) {
    const auto m = cp::solve_modified_cohesion({7e10, 1e6, 1e-9, ri, rk});
    // (2.11) theta F(1, s_min^R) = F(1, s_min^S - s_o)
    EXPECT_NEAR(cp::vdw_force(1.0, m.s_min_soft - m.s_o, ri, rk) / (m.theta * cp::vdw_force(1.0, 1e-9, ri, rk)), 1.0,
                1e-12);
    // (2.12) with both integrals by the test's own quadrature
    const double smax = cp::vdw_cutoff(ri, rk);
    const double lhs = cp::vdw_force(1.0, 1e-9, ri, rk) * 1e-9 + quad_work(1.0, 1e-9, smax, ri, rk);
    const double rhs = m.theta * cp::vdw_force(1.0, 1e-9, ri, rk) * m.s_min_soft +
                       quad_work(1.0, m.s_min_soft - m.s_o, smax - m.s_o, ri, rk);
    EXPECT_NEAR(rhs / lhs, 1.0, 1e-11);
    EXPECT_NEAR(cp::cohesive_energy_soft(m, ri, rk) / lhs, 1.0, 1e-11);
    EXPECT_NEAR(cp::cohesive_energy_real(1e-9, ri, rk) / lhs, 1.0, 1e-11);
  }
}

TEST(ModifiedCohesion, Eq2p10ContinuousAtSminSoftAndZeroBeyondSmax) {
  const double A = 1e-18;
  const auto m = cp::solve_modified_cohesion({7e10, 1e6, 1e-9, kR, kR});
  const double plateau = cp::vdw_force(m.theta * A, 1e-9, kR, kR);  // F_vdw(A^S, s_min^R)
  EXPECT_EQ(cp::modified_vdw_force(A, m.s_min_soft, kR, kR, m), plateau);
  EXPECT_EQ(cp::modified_vdw_force(A, 0.0, kR, kR, m), plateau);
  EXPECT_EQ(cp::modified_vdw_force(A, -2e-8, kR, kR, m), plateau);
  const double above = cp::modified_vdw_force(A, m.s_min_soft * (1.0 + 1e-12), kR, kR, m);
  EXPECT_NEAR(above / plateau, 1.0, 1e-9);
  const double s = 1e-6;
  EXPECT_EQ(cp::modified_vdw_force(A, s, kR, kR, m), cp::vdw_force(A, s - m.s_o, kR, kR));
  EXPECT_EQ(cp::modified_vdw_force(A, m.s_max, kR, kR, m), 0.0);
  EXPECT_EQ(cp::modified_vdw_force(A, 3.0 * m.s_max, kR, kR, m), 0.0);
  EXPECT_GT(cp::modified_vdw_force(A, m.s_max * (1.0 - 1e-12), kR, kR, m), 0.0);
  // the soft plateau is weaker than the real one by theta: F(A^S, s_min^R) = theta F(A^R, s_min^R)
  EXPECT_NEAR(plateau / cp::plain_vdw_force(A, 0.0, kR, kR, 1e-9), m.theta, 1e-15);
}

TEST(ModifiedCohesion, NoSoftening) {
  const auto m = cp::solve_modified_cohesion({7e10, 7e10, 1e-9, kR, kR});
  EXPECT_EQ(m.theta, 1.0);
  EXPECT_EQ(m.s_min_soft, 1e-9);
  EXPECT_EQ(m.s_o, 0.0);
}

TEST(ModifiedCohesion, ClearErrorWithoutSolution) {
  // Y^S > Y^R
  EXPECT_THROW((void)cp::solve_modified_cohesion({7e10, 8e10, 1e-9, kR, kR}), std::invalid_argument);
  EXPECT_THROW((void)cp::solve_modified_cohesion({7e10, 1e6, 0.0, kR, kR}), std::invalid_argument);
  // theta = 1e-10: theta F(s_min^R) < F(s_max), eq. (2.11) has no root below s_max
  EXPECT_THROW((void)cp::solve_modified_cohesion({7e10, 7e10 * 1e-25, 1e-9, kR, kR}), cp::ModifiedCohesionError);
  // theta = 1e-5: (2.11) solvable, but theta F_R s_max ~ 1.9e-10 F_R < E_R ~ 2e-9 F_R: (2.12) is not
  EXPECT_THROW((void)cp::solve_modified_cohesion({7e10, 7e10 * std::pow(1e-5, 2.5), 1e-9, kR, kR}),
               cp::ModifiedCohesionError);
  try {
    (void)cp::solve_modified_cohesion({7e10, 7e10 * std::pow(1e-5, 2.5), 1e-9, kR, kR});
  } catch (const cp::ModifiedCohesionError& e) {
    EXPECT_NE(std::string(e.what()).find("2.12"), std::string::npos) << e.what();
  }
}
