// The coupled CFD-DEM loop with the DEM System (dem_coupling.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "solver/dem/system.hpp"
#include "solver/coupling/cfd_dem_step.hpp"
#include "tests/coupling/helpers.hpp"

namespace cgcm::coupling {
namespace {

using namespace cgcm::gas;  // the gas solver the coupling drives

// Particles on a jittered lattice (no overlaps), random velocities; Table 1 material with
// the DEM's default soft Young's modulus.
dem::System make_dem(const Grid& g, int per_side, double v_scale, const Vec3& gravity) {
  dem::SystemConfig cfg;
  cfg.box.length = {g.length(0), g.length(1), g.length(2)};
  cfg.gravity = {gravity[0], gravity[1], gravity[2]};
  cfg.max_impact_speed = 1.0;
  dem::Particles p;
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> jit(-0.1, 0.1), uv(-1.0, 1.0);
  const double a = g.length(0) / per_side;  // requires a cubic box
  std::uint32_t id = 0;
  for (int k = 0; k < per_side; ++k)
    for (int j = 0; j < per_side; ++j)
      for (int i = 0; i < per_side; ++i)
        p.add({(i + 0.5 + jit(rng)) * a, (j + 0.5 + jit(rng)) * a, (k + 0.5 + jit(rng)) * a},
              {v_scale * uv(rng), v_scale * uv(rng), v_scale * uv(rng)}, 0.5 * test::kD, test::kRhoP, 0, id++);
  return dem::System(cfg, std::move(p));
}

// Gas + particles (with collisions, friction and the DEM sub-steps) conserve the total
// momentum to round-off, and the coupling really exchanges momentum.
TEST(GasDemCoupling, TotalMomentumConservedWithCollisions) {
  const Grid g(6, 6, 6, 3 * test::kD);
  const Vec3 grav{0.0, 0.0, -9.81};
  dem::System dem = make_dem(g, 12, 0.3, grav);  // 1728 particles, phi = 0.23
  GasParams prm;
  prm.gravity = grav;
  GasSolver gas(g, prm);
  TwoWayCoupling cp(g, CouplingParams{});
  CfdDemStep loop(dem, gas, cp, 10);
  EXPECT_DOUBLE_EQ(loop.gas_dt(), 10 * dem.dt());
  const Vec3 p0 = loop.total_momentum();
  double scale = 0.0, msum = 0.0;
  for (std::size_t i = 0; i < dem.particles().n_owned; ++i) {
    scale += dem.particles().mass[i] * cgcm::norm(dem.particles().v[i]);
    msum += dem.particles().mass[i];
  }
  const int intervals = 30;
  scale += msum * 9.81 * loop.gas_dt() * intervals;
  double worst = 0.0;
  for (int s = 0; s < intervals; ++s) {
    loop.step();
    const Vec3 p = loop.total_momentum();
    for (std::size_t d = 0; d < 3; ++d) worst = std::max(worst, std::abs(p[d] - p0[d]));
  }
  const double gas_p = cgcm::norm({gas.momentum()[0], gas.momentum()[1], gas.momentum()[2]});
  std::printf("DEM dt %.3g s, gas dt %.3g s: max |P - P0| / P_scale = %.2e, |P_gas| / P_scale = %.2e; cost: dem %.3f s, map %.3f s, gas %.3f s, interp %.3f s, %zu CG iterations in %zu steps\n",
              dem.dt(), loop.gas_dt(), worst / scale, gas_p / scale, loop.cost().dem, loop.cost().mapping, loop.cost().gas,
              loop.cost().interpolation, loop.cost().pressure_iterations, loop.cost().gas_steps);
  EXPECT_LT(worst, 1e-12 * scale);
  EXPECT_GT(gas_p, 1e-3 * scale);  // momentum did flow into the gas
  double fmax = 0.0;
  for (std::size_t i = 0; i < dem.particles().n_owned; ++i) fmax = std::max(fmax, cgcm::norm(dem.particles().external_force[i]));
  EXPECT_GT(fmax, 0.0);
}

TEST(GasDemCoupling, RejectsInconsistentSetups) {
  const Grid g(6, 6, 6, 3 * test::kD);
  dem::System dem = make_dem(g, 4, 0.0, {0.0, 0.0, -9.81});
  GasParams prm;
  prm.gravity = {0.0, 0.0, -9.81};
  GasSolver gas(g, prm);
  TwoWayCoupling cp(g, CouplingParams{});
  EXPECT_THROW(CfdDemStep(dem, gas, cp, 0), std::invalid_argument);
  GasParams other = prm;
  other.gravity = {0.0, 0.0, -2.45};
  GasSolver gas2(g, other);
  EXPECT_THROW(CfdDemStep(dem, gas2, cp, 5), std::invalid_argument);
  const Grid g2(6, 6, 7, 3 * test::kD);
  GasSolver gas3(g2, prm);
  TwoWayCoupling cp3(g2, CouplingParams{});
  EXPECT_THROW(CfdDemStep(dem, gas3, cp3, 5), std::invalid_argument);
}

}  // namespace
}  // namespace cgcm::coupling
