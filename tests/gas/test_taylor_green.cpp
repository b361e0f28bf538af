// Single-phase validation: 2-D Taylor-Green vortex in the periodic box (gas_solver.hpp).
//   u = U sin(kx) cos(ky) e^{-2 nu k^2 t},  v = -U cos(kx) sin(ky) e^{-2 nu k^2 t},
// an exact Navier-Stokes solution; kinetic energy decays at the rate 4 nu k^2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "solver/gas/gas_solver.hpp"
#include "tests/gas/table1_gas.hpp"

namespace cgcm::gas {
namespace {

struct TgResult {
  double rate = 0.0;        // measured energy decay rate [1/s]
  double rate_exact = 0.0;  // 4 nu k^2
  double l2_error = 0.0;    // ||u - u_exact||_2 / ||u_exact||_2 at t_end
  double max_div = 0.0;
};

TgResult run_tg(int n, double t_end, double dt) {
  const double L = 7.2e-3, U = 0.05;  // 32 cells of 3 d at d = 75 um; Re = U L / nu = 26
  const Grid g(n, n, 1, L / n);
  GasParams prm;
  prm.gas = {test::kRhoG, test::kMuG};
  prm.gravity = {0.0, 0.0, 0.0};
  prm.pressure.rtol = 1e-12;
  GasSolver gas(g, prm);
  const double k = 2.0 * std::numbers::pi / L, nu = test::kMuG / test::kRhoG;
  auto exact = [&](int d, int i, int j, double t) {
    const Vec3 x = g.node(d, i, j, 0);
    const double a = U * std::exp(-2.0 * nu * k * k * t);
    return d == 0 ? a * std::sin(k * x[0]) * std::cos(k * x[1]) : (d == 1 ? -a * std::cos(k * x[0]) * std::sin(k * x[1]) : 0.0);
  };
  for (int d = 0; d < 2; ++d)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) gas.velocity()[static_cast<std::size_t>(d)][g.index(i, j, 0)] = exact(d, i, j, 0.0);
  const double e0 = gas.kinetic_energy();
  const int steps = static_cast<int>(std::lround(t_end / dt));
  TgResult r;
  for (int s = 0; s < steps; ++s) {
    gas.step(dt);
    r.max_div = std::max(r.max_div, gas.max_divergence());
  }
  const double t = steps * dt;
  r.rate = -std::log(gas.kinetic_energy() / e0) / t;
  r.rate_exact = 4.0 * nu * k * k;
  double num = 0, den = 0;
  for (int d = 0; d < 2; ++d)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double ue = exact(d, i, j, t), uc = gas.velocity()[static_cast<std::size_t>(d)][g.index(i, j, 0)];
        num += (uc - ue) * (uc - ue);
        den += ue * ue;
      }
  r.l2_error = std::sqrt(num / den);
  return r;
}

// Decay rate within 1 % at 32 cells per wavelength (3 d cells in a 96 d box).
TEST(GasTaylorGreen, DecayRateWithinOnePercent) {
  const TgResult r = run_tg(32, 0.02, 2e-5);
  const double err = (r.rate - r.rate_exact) / r.rate_exact;
  std::printf("TG n=32: decay rate %.6g 1/s, exact %.6g 1/s, error %.3f %%\n", r.rate, r.rate_exact, 100 * err);
  EXPECT_LT(std::abs(err), 0.01);
  // Hand derivation: sin(kx) is an eigenfunction of the 3-point second difference with
  // eigenvalue -(2 - 2 cos(kh))/h^2, so the semi-discrete energy decays at
  // 4 nu (2 - 2 cos(kh))/h^2 = 4 nu k^2 (1 - (kh)^2/12 + ...): -0.321 % at 32 cells.
  const double h = 7.2e-3 / 32, k = 2.0 * std::numbers::pi / 7.2e-3, nu = test::kMuG / test::kRhoG;
  const double rate_h = 4.0 * nu * (2.0 - 2.0 * std::cos(k * h)) / (h * h);
  EXPECT_NEAR(r.rate, rate_h, 1e-4 * rate_h);
  EXPECT_LT(r.max_div, 1e-8 * 0.05 / (7.2e-3 / 32));  // discrete continuity to the solver tolerance
}

// Spatial order from 16, 32, 64 cells (dt small enough that the time error is negligible):
// the second-order MAC scheme must show order >= 1.8 in both the field error and the
// decay-rate error.
TEST(GasTaylorGreen, SecondOrderInSpace) {
  const int ns[3] = {16, 32, 64};
  TgResult r[3];
  for (int i = 0; i < 3; ++i) r[i] = run_tg(ns[i], 0.01, 1e-5);
  for (int i = 0; i < 3; ++i)
    std::printf("TG n=%d: L2 error %.4e, rate error %.4e\n", ns[i], r[i].l2_error, (r[i].rate - r[i].rate_exact) / r[i].rate_exact);
  for (int i = 0; i < 2; ++i) {
    const double order_field = std::log2(r[i].l2_error / r[i + 1].l2_error);
    const double order_rate = std::log2(std::abs(r[i].rate - r[i].rate_exact) / std::abs(r[i + 1].rate - r[i + 1].rate_exact));
    std::printf("TG order %d->%d: field %.3f, decay rate %.3f\n", ns[i], ns[i + 1], order_field, order_rate);
    EXPECT_GT(order_field, 1.8);
    EXPECT_GT(order_rate, 1.8);
  }
}

}  // namespace
}  // namespace cgcm::gas
