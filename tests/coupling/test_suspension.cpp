// Two-way coupling in a periodic suspension, collisions off (coupling.hpp, gas_solver.hpp):
// homogeneous force balance, mixture momentum, volume bookkeeping, crowded and empty cells.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>
#include <string>

#include "solver/coupling/two_way_coupling.hpp"
#include "solver/physics/drag.hpp"
#include "tests/coupling/helpers.hpp"

namespace cgcm::coupling {
namespace {

using namespace cgcm::gas;  // the gas solver the coupling drives

using test::Cloud;
using test::kD;
using test::kMuG;
using test::kRhoG;
using test::kRhoP;

GasParams gas_params(double g) {
  GasParams p;
  p.gas = {kRhoG, kMuG};
  p.gravity = {0.0, 0.0, -g};
  p.pressure.rtol = 1e-10;
  return p;
}

// m particles per cell side on a lattice of spacing h/m, shifted off the nodes.
Cloud lattice(const Grid& g, int m) {
  Cloud c;
  const double a = g.h() / m;
  for (int k = 0; k < g.n(2) * m; ++k)
    for (int j = 0; j < g.n(1) * m; ++j)
      for (int i = 0; i < g.n(0) * m; ++i) c.add({(i + 0.31) * a, (j + 0.17) * a, (k + 0.42) * a}, {});
  return c;
}

// Steady slip of a homogeneous suspension from the force balance, independent of the solver:
// particle  0 = -V_p grad p_g + f_d + m g,  grad p_g = rho_bar g (uniform, p_g'' = 0),
//   rho_bar = eps rho_g + phi rho_p   =>   f_d = gamma(eps, w) w = V_p eps (rho_p - rho_g) |g|.
// Solved by bisection on the drag law.
double balance_slip(const physics::DragLaw& law, double eps, double g) {
  const double vp = std::numbers::pi * kD * kD * kD / 6.0;
  const double target = vp * eps * (kRhoP - kRhoG) * g;
  auto f = [&](double w) {
    physics::DragState s{kD, eps, w, kRhoG, kMuG};
    return law.coefficient(s) * w - target;
  };
  double lo = 0.0, hi = 10.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

struct HomogeneousCase {
  int m;        // particles per cell side
  double h_over_d;
  physics::DragModel law;
};

class GasHomogeneous : public ::testing::TestWithParam<HomogeneousCase> {};

// Particles on a lattice: phi is uniform (partition of unity), the suspension relaxes to the
// drag law's force balance at that phi. Mean slip within 0.1 % after 12 relaxation times.
TEST_P(GasHomogeneous, MeanSlipMatchesDragForceBalance) {
  const HomogeneousCase hc = GetParam();
  const Grid g(4, 4, 4, hc.h_over_d * kD);
  Cloud c = lattice(g, hc.m);
  const double phi = static_cast<double>(c.size()) * std::numbers::pi * kD * kD * kD / 6.0 / g.volume();
  const double eps = 1.0 - phi;
  physics::DragLaw law;
  law.model = hc.law;
  const double w_ref = balance_slip(law, eps, 9.81);
  // particle relaxation time at the balance: m / gamma
  const double gam = law.coefficient({kD, eps, w_ref, kRhoG, kMuG});
  const double tau = c.m[0] / gam;

  GasSolver gas(g, gas_params(9.81));
  TwoWayCoupling cp(g, CouplingParams{law, MappingKernel::tsc});
  cp.initialize(c.view(), gas);
  const double dt = 1e-4;
  const int steps = static_cast<int>(12.0 * tau / dt);
  for (int s = 0; s < steps; ++s) {
    cp.step(c.view(), gas, dt, c.f);
    c.advance(dt, gas.params().gravity);
  }
  double slip = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) slip += cp.gas_velocity_at(gas, c.x[i])[2] - c.v[i][2];
  slip /= static_cast<double>(c.size());
  std::printf("phi = %.4f (%s): mean slip %.6g m/s, force balance %.6g m/s (%.3f %%), tau = %.3g s, %d steps\n", phi,
              std::string(physics::to_string(hc.law)).c_str(), slip, w_ref, 100 * (slip / w_ref - 1), tau, steps);
  EXPECT_NEAR(slip, w_ref, 1e-3 * w_ref);
  // phi uniform, so the periodic pressure carries no gradient: grad p_g = rho_bar g
  double gp_max = 0.0;
  for (int d = 0; d < 3; ++d)
    for (std::size_t q = 0; q < g.cells(); ++q) gp_max = std::max(gp_max, std::abs(gas.pressure_gradient(d, q)));
  EXPECT_LT(gp_max, 1e-6 * gas.mixture_density() * 9.81);
  EXPECT_NEAR(gas.mixture_density(), eps * kRhoG + phi * kRhoP, 1e-12 * kRhoP);
}

INSTANTIATE_TEST_SUITE_P(Lattices, GasHomogeneous,
                         ::testing::Values(HomogeneousCase{2, 3.0, physics::DragModel::wen_yu},        // phi = 0.155
                                           HomogeneousCase{2, 2.4077, physics::DragModel::wen_yu},     // phi = 0.300
                                           HomogeneousCase{2, 2.4077, physics::DragModel::beetstra}),
                         [](const auto& p) {
                           return std::string(p.param.h_over_d > 2.5 ? "phi0_155_" : "phi0_300_") + std::string(physics::to_string(p.param.law));
                         });

// Random suspension with random particle velocities and gravity: the total momentum of gas
// and particles is conserved to round-off (the periodic drive carries exactly the mixture
// weight, the gas sink is exactly minus the particle force), for a loose pressure tolerance too.
TEST(GasSuspension, MixtureMomentumConserved) {
  for (double rtol : {1e-10, 1e-3}) {
    const Grid g(8, 8, 8, 3 * kD);
    Cloud c = test::random_cloud(2500, {g.length(0), g.length(1), g.length(2)}, 0.2, 42);
    GasParams prm = gas_params(9.81);
    prm.pressure.rtol = rtol;
    GasSolver gas(g, prm);
    TwoWayCoupling cp(g, CouplingParams{});
    cp.initialize(c.view(), gas);
    const Vec3 p0 = c.momentum();
    const double msum = std::accumulate(c.m.begin(), c.m.end(), 0.0);
    double pscale = 0.0;
    for (std::size_t i = 0; i < c.size(); ++i) pscale += c.m[i] * std::sqrt(c.v[i][0] * c.v[i][0] + c.v[i][1] * c.v[i][1] + c.v[i][2] * c.v[i][2]);
    const double dt = 1e-4;
    const int steps = 60;
    pscale += msum * 9.81 * dt * steps;  // the weight impulse that the drive must cancel
    double worst = 0.0;
    for (int s = 0; s < steps; ++s) {
      cp.step(c.view(), gas, dt, c.f);
      c.advance(dt, prm.gravity);
      const Vec3 pg = gas.momentum(), pp = c.momentum();
      for (std::size_t d = 0; d < 3; ++d) worst = std::max(worst, std::abs(pg[d] + pp[d] - p0[d]));
    }
    std::printf("rtol %.0e: max |P(t) - P(0)| / P_scale = %.2e\n", rtol, worst / pscale);
    EXPECT_LT(worst, 1e-12 * pscale) << "rtol " << rtol;
  }
}

// int eps + int phi = box volume to round-off, on every MAC location, and the gas's eps is
// the mapped one (no floor reached), as the particles move.
TEST(GasSuspension, GasAndSolidVolumesFillTheBox) {
  const Grid g(6, 5, 7, 3 * kD);
  Cloud c = test::random_cloud(1500, {g.length(0), g.length(1), g.length(2)}, 0.3, 9);
  GasSolver gas(g, gas_params(9.81));
  TwoWayCoupling cp(g, CouplingParams{});
  cp.initialize(c.view(), gas);
  const double vp = cp.particle_volume(), vc = g.cell_volume(), vol = g.volume();
  for (int s = 0; s < 20; ++s) {
    cp.step(c.view(), gas, 1e-4, c.f);
    const auto& ec = gas.void_fraction();
    EXPECT_NEAR(std::accumulate(ec.begin(), ec.end(), 0.0) * vc + vp, vol, 1e-13 * vol);
    for (const auto& ef : gas.face_void_fraction()) EXPECT_NEAR(std::accumulate(ef.begin(), ef.end(), 0.0) * vc + vp, vol, 1e-13 * vol);
    EXPECT_NEAR(cp.mapped_solid_volume(), vp, 1e-13 * vp);
    c.advance(1e-4, gas.params().gravity);
  }
}

// A block of 3^3 cells packed to phi = 0.6 (so the centre cell maps to ~0.6 with the
// 3-cell TSC kernel) among empty cells, and one overfilled to phi = 0.93, beyond the eps
// floor: the steps stay finite, eps stays in [floor, 1], and continuity holds to the solver
// tolerance where the floor is not reached.
TEST(GasSuspension, CrowdedAndEmptyCellsStayFinite) {
  const double vp = std::numbers::pi * kD * kD * kD / 6.0;
  for (double phi_block : {0.6, 0.93}) {
    const Grid g(8, 8, 8, 3 * kD);
    const double side = 3 * g.h();
    const auto n = static_cast<int>(std::lround(phi_block * side * side * side / vp));
    Cloud c;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0), uv(-0.5, 0.5);
    const double x0 = 2.0 * g.h();
    for (int i = 0; i < n; ++i) c.add({x0 + u(rng) * side, x0 + u(rng) * side, x0 + u(rng) * side}, {uv(rng), uv(rng), uv(rng)});
    GasSolver gas(g, gas_params(9.81));
    TwoWayCoupling cp(g, CouplingParams{});
    cp.initialize(c.view(), gas);
    double phi_max = 0.0;
    int empty = 0;
    for (double v : cp.solid_fraction()) {
      phi_max = std::max(phi_max, v);
      empty += v == 0.0 ? 1 : 0;
    }
    std::printf("block phi %.2f (%d particles): max mapped phi = %.3f, %d empty cells\n", phi_block, n, phi_max, empty);
    EXPECT_GT(empty, 200);
    if (phi_block < 0.7) {
      EXPECT_GT(phi_max, 0.5);
      EXPECT_LT(phi_max, 1.0 - gas.params().eps_floor);
    } else {
      EXPECT_GT(phi_max, 1.0 - gas.params().eps_floor);  // floor engaged
    }
    for (int s = 0; s < 30; ++s) {
      const GasStepStats st = cp.step(c.view(), gas, 1e-4, c.f);
      c.advance(1e-4, gas.params().gravity);
      for (const auto& f : c.f) ASSERT_TRUE(is_finite(f));
      for (double e : gas.void_fraction()) {
        ASSERT_GE(e, gas.params().eps_floor);
        ASSERT_LE(e, 1.0);
      }
      for (const auto& ud : gas.velocity())
        for (double v : ud) ASSERT_TRUE(std::isfinite(v));
      if (phi_block < 0.7) {
        EXPECT_LT(st.continuity_residual, 1e-8);
      }
    }
  }
}

}  // namespace
}  // namespace cgcm::coupling
