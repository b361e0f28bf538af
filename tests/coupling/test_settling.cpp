// One particle settling in the periodic box (coupling.hpp): its slip reaches the Wen & Yu
// terminal velocity of Table 1, and its approach follows the drag law's relaxation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "solver/coupling/two_way_coupling.hpp"
#include "solver/physics/characteristic_scales.hpp"
#include "solver/physics/drag.hpp"
#include "tests/coupling/helpers.hpp"

namespace cgcm::coupling {
namespace {

using namespace cgcm::gas;  // the gas solver the coupling drives

using test::kD;
using test::kMuG;
using test::kRhoG;
using test::kRhoP;

struct SettlingRun {
  std::vector<double> t, slip, fall;  // local slip u_g(x_p) - v_p and fall speed relative to the mean gas
};

SettlingRun settle(double g_mag, double t_end, double dt, int n_cells, double h_over_d, double x_frac = 0.37) {
  const Grid g(n_cells, n_cells, n_cells, h_over_d * kD);
  GasParams prm;
  prm.gas = {kRhoG, kMuG};
  prm.gravity = {0.0, 0.0, -g_mag};
  GasSolver gas(g, prm);
  TwoWayCoupling cp(g, CouplingParams{});
  test::Cloud c;
  c.add({x_frac * g.length(0), 0.52 * g.length(1), 0.61 * g.length(2)}, {});
  cp.initialize(c.view(), gas);
  SettlingRun r;
  const int steps = static_cast<int>(std::lround(t_end / dt));
  for (int s = 0; s < steps; ++s) {
    cp.step(c.view(), gas, dt, c.f);
    c.advance(dt, prm.gravity);
    const double ug = cp.gas_velocity_at(gas, c.x[0])[2];
    const double u_mean = gas.momentum()[2] / (kRhoG * (g.volume() - cp.particle_volume()));
    r.t.push_back((s + 1) * dt);
    r.slip.push_back(ug - c.v[0][2]);
    r.fall.push_back(u_mean - c.v[0][2]);
  }
  return r;
}

// The drag law's relaxation of an isolated particle from rest, m dw/dt = W - gamma(w) w,
// W = V_p (rho_p - rho_g) g (eps = 1), by RK4 with step h: w at the times t_k = k h.
std::vector<double> relaxation_reference(double g_mag, double t_end, double h) {
  const double vp = std::numbers::pi * kD * kD * kD / 6.0, m = kRhoP * vp, weight = vp * (kRhoP - kRhoG) * g_mag;
  const physics::DragLaw law;
  auto rhs = [&](double w) { return (weight - law.coefficient({kD, 1.0, w, kRhoG, kMuG}) * w) / m; };
  const auto n = static_cast<std::size_t>(std::lround(t_end / h));
  std::vector<double> out(n + 1, 0.0);
  double w = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double k1 = rhs(w), k2 = rhs(w + 0.5 * h * k1), k3 = rhs(w + 0.5 * h * k2), k4 = rhs(w + h * k3);
    out[i + 1] = w += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return out;
}

// First time at which w(t) reaches (1 - 1/e) of w_final (linear interpolation).
double e_folding_time(const std::vector<double>& t, const std::vector<double>& w, double w_final) {
  const double target = (1.0 - std::exp(-1.0)) * w_final;
  for (std::size_t i = 1; i < w.size(); ++i)
    if (w[i] >= target) return t[i - 1] + (t[i] - t[i - 1]) * (target - w[i - 1]) / (w[i] - w[i - 1]);
  return std::nan("");
}

struct SettlingCase {
  double g;
  double v_t_table1;  // printed in Table 1 [m/s]
};

class GasSettling : public ::testing::TestWithParam<SettlingCase> {};

TEST_P(GasSettling, ReachesTable1TerminalVelocity) {
  const SettlingCase sc = GetParam();
  const double tau_st = physics::stokes_relaxation_time(kD, kRhoP, kMuG);  // 0.026 s
  const SettlingRun r = settle(sc.g, 8.0 * tau_st, 1e-4, 8, 3.0);
  const double slip_end = r.slip.back();
  // cross-check only: cgcm::physics's own v_t (errata #15: within 0.3 % of Table 1)
  physics::ScaleInputs in;
  in.g = sc.g;
  const double v_t_lib = physics::characteristic_scales(in).v_t;
  std::printf("g = %.2f: slip %.5f m/s after 8 tau_St, Table 1 v_t %.4f (%.2f %%), library v_t %.5f; fall speed vs mean gas %.5f (%.1f %%)\n",
              sc.g, slip_end, sc.v_t_table1, 100 * (slip_end / sc.v_t_table1 - 1), v_t_lib, r.fall.back(),
              100 * (r.fall.back() / sc.v_t_table1 - 1));
  EXPECT_NEAR(slip_end, sc.v_t_table1, 0.02 * sc.v_t_table1);
  EXPECT_NEAR(v_t_lib, sc.v_t_table1, 0.003 * sc.v_t_table1);
  // settled: over the last tau_St the slip changes by < 0.5 % (a quarter of the tolerance)
  const std::size_t n = r.slip.size(), back = static_cast<std::size_t>(std::lround(tau_st / 1e-4));
  EXPECT_NEAR(r.slip[n - 1 - back], slip_end, 5e-3 * slip_end);
  // Approach: e-folding time of the slip vs the isolated-particle drag-law relaxation.
  // Expected to be somewhat longer: the particle entrains the gas in its kernel volume
  // (~2.5 cells of 3 d: gas mass ~ 0.1 m_p, so ~10 % more inertia), which also makes the
  // particle fall ~10 % faster than v_t relative to the mean gas. Bound: within 15 %.
  const double fine = 1e-6;
  const std::vector<double> ref = relaxation_reference(sc.g, r.t.back(), fine);
  std::vector<double> t_ref(ref.size());
  for (std::size_t i = 0; i < ref.size(); ++i) t_ref[i] = static_cast<double>(i) * fine;
  std::vector<double> t_sim{0.0}, w_sim{0.0};
  t_sim.insert(t_sim.end(), r.t.begin(), r.t.end());
  w_sim.insert(w_sim.end(), r.slip.begin(), r.slip.end());
  const double tau_sim = e_folding_time(t_sim, w_sim, slip_end), tau_law = e_folding_time(t_ref, ref, ref.back());
  std::printf("   approach e-folding time %.5f s, drag-law relaxation %.5f s (%.1f %%); slip at tau_St %.4f vs %.4f\n", tau_sim,
              tau_law, 100 * (tau_sim / tau_law - 1), r.slip[back - 1], ref[static_cast<std::size_t>(std::lround(tau_st / fine))]);
  EXPECT_NEAR(tau_sim, tau_law, 0.15 * tau_law);
}

INSTANTIATE_TEST_SUITE_P(Table1, GasSettling, ::testing::Values(SettlingCase{9.81, 0.219}, SettlingCase{2.45, 0.0597}),
                         [](const auto& p) { return p.param.g > 5.0 ? std::string("g9_81") : std::string("g2_45"); });

// Per cell, the gas's drag density equals minus the mapped particle drags, -sum_i W f_d,i / V_c
// (paper: Phi_d = -sum_cell f_{g->p} / V_c), at steady state: the two differ only by
// W gamma (u^{n+1} - u^n)(x_p) / V_c - K (u^{n+1} - u^n) (coupling.hpp).
//  * a fixed random bed of 500 particles (gas relaxation time rho_g V / (N gamma) ~ 1 ms): the
//    gas reaches a true steady state, the difference -> 0;
//  * settling particle: steady only in the particle's frame; the gas at a fixed face changes per
//    step by ~ (v_p dt / h) u', u' ~ 0.1 w the self-induced velocity, so the bound is 0.1 v_p dt / h.
double drag_density_mismatch(bool hold_particle, double& bound) {
  const Grid g(8, 8, 8, 3 * kD);
  GasParams prm;
  prm.gravity = {0.0, 0.0, -9.81};
  prm.pressure.rtol = 1e-12;
  GasSolver gas(g, prm);
  TwoWayCoupling cp(g, CouplingParams{});
  test::Cloud c;
  if (hold_particle) c = test::random_cloud(500, {g.length(0), g.length(1), g.length(2)}, 0.0, 99);
  else c.add({0.37 * g.length(0), 0.52 * g.length(1), 0.61 * g.length(2)}, {});
  cp.initialize(c.view(), gas);
  const double dt = 1e-4, vp = std::numbers::pi * kD * kD * kD / 6.0;
  double rel = 0.0;
  // settling: 7.7 tau_St; fixed bed: 40 ms = 30 drag relaxation times of the gas
  const int steps = hold_particle ? 400 : 2000;
  for (int s = 0; s < steps; ++s) {
    cp.step(c.view(), gas, dt, c.f);
    if (s == steps - 1) {
      // particle drag f_d = f_{g->p} + V_p grad p_g at the mapping position
      double worst = 0.0, scale = 0.0;
      for (int d = 0; d < 3; ++d) {
        const auto du = static_cast<std::size_t>(d);
        std::vector<double> mapped(g.cells(), 0.0);
        for (std::size_t i = 0; i < c.size(); ++i) {
          const Vec3 gp = cp.pressure_gradient_at(gas, c.x[i]);
          stencil(g, d, c.x[i], MappingKernel::tsc).scatter(mapped, -(c.f[i][du] + vp * gp[du]) / g.cell_volume());
        }
        for (std::size_t q = 0; q < g.cells(); ++q) {
          const double gas_side = cp.fields().drag_source[du][q] - cp.fields().drag_coefficient[du][q] * gas.velocity()[du][q];
          worst = std::max(worst, std::abs(gas_side - mapped[q]));
          scale = std::max(scale, std::abs(mapped[q]));
        }
      }
      rel = worst / scale;
      bound = hold_particle ? 1e-8 : 0.1 * std::abs(c.v[0][2]) * dt / g.h();
    }
    if (!hold_particle) c.advance(dt, prm.gravity);
  }
  return rel;
}

TEST(GasSettlingExchange, GasDragDensityIsMinusMappedParticleDragAtSteadyState) {
  for (bool hold : {true, false}) {
    double bound = 0.0;
    const double rel = drag_density_mismatch(hold, bound);
    std::printf("%s: max per-face |gas drag density + sum W f_d / V_c| = %.2e of max |Phi_d| (bound %.1e)\n",
                hold ? "fixed random bed" : "settling particle", rel, bound);
    EXPECT_LT(rel, bound);
  }
}

// The terminal slip does not depend on where the particle sits relative to the grid: with
// the TSC kernel the particle's own phi at its centre varies only between ~0.0024 and ~0.004
// (cell centre), so v_t stays within 2 % of Table 1 at a cell centre too (with the linear
// CIC kernel a particle on a cell centre sees phi = V_p/V_c = 0.019 and settles ~4 % slow).
TEST(GasSettlingPosition, TerminalSlipAtCellCentre) {
  const double tau_st = physics::stokes_relaxation_time(kD, kRhoP, kMuG);
  const SettlingRun r = settle(9.81, 8.0 * tau_st, 1e-4, 8, 3.0, 0.5 / 8.0);  // x on a cell centre
  std::printf("cell centre: slip %.5f m/s (%.2f %% from Table 1)\n", r.slip.back(), 100 * (r.slip.back() / 0.219 - 1));
  EXPECT_NEAR(r.slip.back(), 0.219, 0.02 * 0.219);
}

}  // namespace
}  // namespace cgcm::coupling
