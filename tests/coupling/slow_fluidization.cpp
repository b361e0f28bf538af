// Slow (label slow): a reduced periodic fluidization, Fr_p = 65 (d = 75 um, g = 9.81,
// Table 1), <phi> = 0.10, collisions on (DEM defaults), 8 x 8 x 32 cells of 3 d
// (24 d x 24 d x 96 d), the default coupling interval (a gas step of 3.8e-5 s at the default DEM
// step), from a jittered lattice at rest, 6 tau_St.
// Checks that the coupled system stays stable, that the homogeneous suspension breaks up into
// clusters (phi variance well above the random-placement value), and that the domain-mean
// granular temperature levels off. ~2 min on a loaded 2-core machine.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "solver/dem/observables.hpp"
#include "solver/dem/system.hpp"
#include "solver/coupling/cfd_dem_step.hpp"
#include "solver/physics/characteristic_scales.hpp"
#include "tests/coupling/helpers.hpp"

namespace cgcm::coupling {
namespace {

using namespace cgcm::gas;  // the gas solver the coupling drives

double variance(const std::vector<double>& f) {
  double m = 0, v = 0;
  for (double x : f) m += x;
  m /= static_cast<double>(f.size());
  for (double x : f) v += (x - m) * (x - m);
  return v / static_cast<double>(f.size());
}

using dem::granular_temperature;


TEST(GasFluidizationSlow, ClustersFormAndTemperatureLevelsOff) {
  const double d = test::kD;
  const Grid g(8, 8, 32, 3 * d);
  dem::SystemConfig cfg;
  cfg.box.length = {g.length(0), g.length(1), g.length(2)};
  cfg.gravity = {0.0, 0.0, -9.81};
  dem::Particles p;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jit(-0.15, 0.15);
  const double a = 1.7227 * d;  // lattice spacing for phi = (pi/6) / 1.7227^3 = 0.102
  const int mx = static_cast<int>(g.length(0) / a), mz = static_cast<int>(g.length(2) / a);
  const double ax = g.length(0) / mx, az = g.length(2) / mz;
  std::uint32_t id = 0;
  for (int k = 0; k < mz; ++k)
    for (int j = 0; j < mx; ++j)
      for (int i = 0; i < mx; ++i)
        p.add({(i + 0.5 + jit(rng)) * ax, (j + 0.5 + jit(rng)) * ax, (k + 0.5 + jit(rng)) * az}, {}, 0.5 * d, test::kRhoP, 0, id++);
  const std::size_t n_particles = p.n_owned;
  dem::System dem(cfg, std::move(p));
  GasParams prm;
  prm.gravity = {0.0, 0.0, -9.81};
  GasSolver gas(g, prm);
  TwoWayCoupling cp(g, CouplingParams{});
  CfdDemStep loop(dem, gas, cp, kDefaultDemStepsPerGasStep);
  loop.set_max_cfl(0.5);

  // random-placement reference: the same particles placed uniformly at random
  double var_random = 0.0;
  {
    test::Cloud c = test::random_cloud(n_particles, {g.length(0), g.length(1), g.length(2)}, 0.0, 77);
    TwoWayCoupling r(g, CouplingParams{});
    GasSolver gr(g, prm);
    r.map(c.view(), gr);
    var_random = variance(r.solid_fraction());
  }

  const double tau = physics::stokes_relaxation_time(d, test::kRhoP, test::kMuG);
  const auto per_tau = static_cast<std::size_t>(std::lround(tau / loop.gas_dt()));
  std::vector<double> temp;
  double var_end = 0.0;
  for (int k = 1; k <= 6; ++k) {
    loop.run(per_tau);  // throws if the gas CFL exceeds 0.5 or the DEM sees a non-finite state
    temp.push_back(granular_temperature(dem.particles()));
    var_end = variance(cp.solid_fraction());
    std::printf("t = %d tau_St: T = %.3e m^2/s^2, var(phi) = %.3e (random placement %.3e)\n", k, temp.back(), var_end, var_random);
  }
  const auto& c = loop.cost();
  std::printf("cost: DEM %.1f s, mapping %.1f s, gas %.1f s, interpolation %.1f s; %.2f CG iterations per gas step\n", c.dem,
              c.mapping, c.gas, c.interpolation, static_cast<double>(c.pressure_iterations) / static_cast<double>(c.gas_steps));
  EXPECT_GT(var_end, 2.0 * var_random);                     // clusters
  EXPECT_GT(temp[5], 50.0 * temp[0]);                       // drag-driven fluctuations grew
  EXPECT_NEAR(temp[5], temp[4], 0.2 * temp[5]);             // levelled off over the last tau_St
}

}  // namespace
}  // namespace cgcm::coupling
