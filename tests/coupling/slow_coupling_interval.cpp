// Slow (label slow): accuracy and cost of the coupling interval (DEM sub-steps per gas
// step) and of the pressure-solver tolerance in a DEM-gas suspension, Table 1 particles
// (d = 75 um, g = 9.81) at <phi> = 0.10, collisions on, cells of 3 d, 8^3 cells, run for
// one tau_St from rest. Prints the table for solver/gas/README.md.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "solver/dem/system.hpp"
#include "solver/coupling/cfd_dem_step.hpp"
#include "solver/physics/characteristic_scales.hpp"
#include "tests/coupling/helpers.hpp"

namespace cgcm::coupling {
namespace {

using namespace cgcm::gas;  // the gas solver the coupling drives

struct Outcome {
  double slip = 0.0;  // mean u_g(x_i) - v_i (z) [m/s]
  double temperature = 0.0;  // granular temperature [m^2/s^2]
  double wall = 0.0;
  double gas_share = 0.0;  // (mapping + gas + interpolation) / total
  double cg_per_step = 0.0;
  double cfl = 0.0;
};

Outcome run(int n_sub, double rtol) {
  const Grid g(8, 8, 8, 3 * test::kD);
  const Vec3 grav{0.0, 0.0, -9.81};
  dem::SystemConfig cfg;
  cfg.safety = 0.5;  // dt = 7.52e-7 s: the table's DEM steps per gas step are counted at this step
  cfg.box.length = {g.length(0), g.length(1), g.length(2)};
  cfg.gravity = {grav[0], grav[1], grav[2]};
  dem::Particles p;
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> jit(-0.15, 0.15), uv(-0.05, 0.05);
  const int per_side = 14;  // phi = 14^3 (pi/6) / 24^3 = 0.104
  const double a = g.length(0) / per_side;
  std::uint32_t id = 0;
  for (int k = 0; k < per_side; ++k)
    for (int j = 0; j < per_side; ++j)
      for (int i = 0; i < per_side; ++i)
        p.add({(i + 0.5 + jit(rng)) * a, (j + 0.5 + jit(rng)) * a, (k + 0.5 + jit(rng)) * a}, {uv(rng), uv(rng), uv(rng)},
              0.5 * test::kD, test::kRhoP, 0, id++);
  dem::System dem(cfg, std::move(p));
  GasParams prm;
  prm.gravity = grav;
  prm.pressure.rtol = rtol;
  GasSolver gas(g, prm);
  TwoWayCoupling cp(g, CouplingParams{});
  CfdDemStep loop(dem, gas, cp, n_sub);
  const double tau_st = physics::stokes_relaxation_time(test::kD, test::kRhoP, test::kMuG);
  const auto intervals = static_cast<std::size_t>(std::lround(tau_st / loop.gas_dt()));
  const auto t0 = std::chrono::steady_clock::now();
  Outcome o;
  for (std::size_t s = 0; s < intervals; ++s) {
    loop.step();
    o.cfl = std::max(o.cfl, gas.cfl(loop.gas_dt()).convective);
  }
  o.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const dem::Particles& q = dem.particles();
  Vec3 vm{};
  for (std::size_t i = 0; i < q.n_owned; ++i) {
    const Vec3 x{q.x[i].x, q.x[i].y, q.x[i].z};
    o.slip += cp.gas_velocity_at(gas, x)[2] - q.v[i].z;
    for (int d = 0; d < 3; ++d) vm[static_cast<std::size_t>(d)] += q.v[i][d];
  }
  const auto n = static_cast<double>(q.n_owned);
  o.slip /= n;
  vm *= 1.0 / n;
  for (std::size_t i = 0; i < q.n_owned; ++i)
    for (int d = 0; d < 3; ++d) o.temperature += (q.v[i][d] - vm[static_cast<std::size_t>(d)]) * (q.v[i][d] - vm[static_cast<std::size_t>(d)]);
  o.temperature /= 3.0 * n;
  const auto& c = loop.cost();
  o.gas_share = (c.mapping + c.gas + c.interpolation) / (c.mapping + c.gas + c.interpolation + c.dem);
  o.cg_per_step = static_cast<double>(c.pressure_iterations) / static_cast<double>(c.gas_steps);
  return o;
}

// Coupling interval: the drag is held over the interval, a first-order lag of relative size
// dt_gas / tau_p(eps) (tau_p = m / gamma ~ 0.02 s at phi = 0.1): <= 0.4 % at 100 sub-steps.
// Asserted: slip within 1 % of the 5-sub-step run.
TEST(GasCouplingIntervalSlow, SlipInsensitiveToInterval) {
  std::printf("| DEM steps / gas step | gas dt [s] | mean slip [m/s] | T [m^2/s^2] | max CFL | CG it/step | gas+coupling share | wall [s] |\n|---|---|---|---|---|---|---|---|\n");
  const Outcome ref = run(5, 1e-8);
  for (int n_sub : {5, 20, 50, 100}) {
    const Outcome o = n_sub == 5 ? ref : run(n_sub, 1e-8);
    std::printf("| %d | %.3g | %.5f | %.3e | %.3f | %.1f | %.0f %% | %.1f |\n", n_sub, n_sub * 7.52e-7, o.slip, o.temperature, o.cfl,
                o.cg_per_step, 100 * o.gas_share, o.wall);
    EXPECT_NEAR(o.slip, ref.slip, 0.01 * std::abs(ref.slip)) << n_sub;
  }
}

// Pressure tolerance at 50 sub-steps: the slip must not depend on it beyond 0.1 % down to 1e-4.
TEST(GasCouplingIntervalSlow, SlipInsensitiveToPressureTolerance) {
  std::printf("| pressure rtol | mean slip [m/s] | T [m^2/s^2] | CG it/step | wall [s] |\n|---|---|---|---|---|\n");
  const Outcome ref = run(50, 1e-10);
  for (double rtol : {1e-10, 1e-8, 1e-6, 1e-4}) {
    const Outcome o = rtol == 1e-10 ? ref : run(50, rtol);
    std::printf("| %.0e | %.5f | %.3e | %.1f | %.1f |\n", rtol, o.slip, o.temperature, o.cg_per_step, o.wall);
    EXPECT_NEAR(o.slip, ref.slip, 1e-3 * std::abs(ref.slip)) << rtol;
  }
}

}  // namespace
}  // namespace cgcm::coupling
