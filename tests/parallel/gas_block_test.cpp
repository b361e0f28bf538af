// The gas phase and the two-way coupling on a block per rank (gas::Distribution,
// parallel::GasDistribution; issue 15), run at 1, 2, 3 and 4 ranks
// (tests/parallel/CMakeLists.txt). Every rank also runs the scene serially on the whole
// grid, and the decomposed fields (by global cell) and particles (by id) are compared
// with it. The two differ by the pressure solver (hypre PFMG-PCG against FFT-PCG, both at
// rtol 1e-12) and by summation order (halo sums), so the bounds are set by the solver
// tolerance, not by round-off alone; the measured differences (printed) are 10-1000 times
// smaller.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <vector>

#include "solver/coupling/cfd_dem_step.hpp"
#include "solver/coupling/two_way_coupling.hpp"
#include "solver/dem/system.hpp"
#include "solver/gas/gas_solver.hpp"
#include "solver/parallel/decomposition.hpp"
#include "solver/parallel/gas_distribution.hpp"
#include "solver/parallel/mpi_halo.hpp"
#include "tests/coupling/helpers.hpp"
#include "tests/parallel/mpi_test_util.hpp"

namespace cgcm::parallel {
namespace {

using coupling::test::kD;
using test::allgather, test::max_over_ranks, test::world_rank, test::world_size;
using coupling::test::kRhoP;

const Vec3 kGravity{0.0, 0.0, -9.81};

// 6 x 6 x 8 cells of 3 d; particles on a jittered lattice (phi ~ 0.2, no overlaps) with
// random velocities, Table 1 material; a rising gas column is not needed: gravity, the
// mean drive and the particles' random motion make every term of the gas step nonzero.
gas::Grid grid() { return gas::Grid(6, 6, 8, 3.0 * kD); }

dem::SystemConfig dem_config(const gas::Grid& g) {
  dem::SystemConfig cfg;
  cfg.box.length = {g.length(0), g.length(1), g.length(2)};
  cfg.gravity = {kGravity[0], kGravity[1], kGravity[2]};
  cfg.max_impact_speed = 1.0;
  return cfg;
}

dem::Particles particles(const gas::Grid& g) {
  dem::Particles p;
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> jit(-0.1, 0.1), uv(-1.0, 1.0);
  const int m[3] = {10, 10, 13};  // lattice spacing ~1.8 d
  std::uint32_t id = 0;
  for (int k = 0; k < m[2]; ++k)
    for (int j = 0; j < m[1]; ++j)
      for (int i = 0; i < m[0]; ++i)
        p.add({(i + 0.5 + jit(rng)) * g.length(0) / m[0], (j + 0.5 + jit(rng)) * g.length(1) / m[1],
               (k + 0.5 + jit(rng)) * g.length(2) / m[2]},
              {0.3 * uv(rng), 0.3 * uv(rng), 0.3 * uv(rng)}, 0.5 * kD, kRhoP, 0, id++);
  return p;
}

gas::GasParams gas_params() {
  gas::GasParams prm;
  prm.gravity = kGravity;
  prm.pressure.rtol = 1e-12;
  return prm;
}

coupling::ParticleView view(const dem::Particles& p) {
  const std::size_t n = p.n_owned;
  return {std::span(p.x.data(), n), std::span(p.v.data(), n), std::span(p.radius.data(), n), std::span(p.mass.data(), n)};
}

// Largest |decomposed - serial| over this rank's owned cells of the gas velocity (3 face
// fields), the pressure and the cell void fraction, each relative to the serial field's
// largest |value|; the maximum over ranks.
struct FieldErrors {
  double u = 0.0, p = 0.0, eps = 0.0;
};
FieldErrors compare_fields(const gas::GasSolver& serial, const gas::GasSolver& block) {
  const gas::Grid& g = serial.grid();
  const gas::CellLayout& l = block.layout();
  auto scale = [](const std::vector<double>& f) {
    double m = 0.0;
    for (double v : f) m = std::max(m, std::abs(v));
    return m > 0.0 ? m : 1.0;
  };
  double u_scale = 0.0;
  for (const auto& ud : serial.velocity()) u_scale = std::max(u_scale, scale(ud));
  const double p_scale = scale(serial.pressure());
  FieldErrors e;
  const auto& lo = l.first_cell();
  for (int k = 0; k < l.cells()[2]; ++k)
    for (int j = 0; j < l.cells()[1]; ++j)
      for (int i = 0; i < l.cells()[0]; ++i) {
        const std::size_t c = l.index(i, j, k), s = g.index(lo[0] + i, lo[1] + j, lo[2] + k);
        for (std::size_t d = 0; d < 3; ++d)
          e.u = std::max(e.u, std::abs(block.velocity()[d][c] - serial.velocity()[d][s]) / u_scale);
        e.p = std::max(e.p, std::abs(block.pressure()[c] - serial.pressure()[s]) / p_scale);
        e.eps = std::max(e.eps, std::abs(block.void_fraction()[c] - serial.void_fraction()[s]));
      }
  return {max_over_ranks(e.u), max_over_ranks(e.p), max_over_ranks(e.eps)};
}

struct Blocks {
  gas::Grid g = grid();
  std::shared_ptr<const Decomposition> dec;
  std::shared_ptr<const GasDistribution> dist;
  Blocks() {
    dec = std::make_shared<const Decomposition>(MPI_COMM_WORLD, Vec3{g.length(0), g.length(1), g.length(2)},
                                                std::array<int, 3>{0, 0, 0}, g.dims());
    dist = std::make_shared<const GasDistribution>(*dec);
  }
};

// Five gas steps with the particles held still: the mapped fields, the gas state and every
// particle's force f_{g->p} equal the serial ones to the solver tolerance; mass-like sums
// (V_p, rho_bar, the mapped solid volume) are global.
TEST(GasBlock, GasStepsAndParticleForcesMatchTheSerialRun) {
  Blocks s;
  const dem::SystemConfig cfg = dem_config(s.g);
  dem::Particles all = particles(s.g);
  dem::Particles mine = all;
  keep_owned(mine, *s.dec, cfg.box);

  gas::GasSolver serial(s.g, gas_params());
  coupling::TwoWayCoupling serial_cp(s.g, {});
  gas::GasSolver block(s.g, gas_params(), s.dist);
  coupling::TwoWayCoupling block_cp(s.g, {}, s.dist);
  serial_cp.initialize(view(all), serial);
  block_cp.initialize(view(mine), block);
  // sums of 1300 particles or 288 cells in another order: within n epsilon ~ 1.5e-13
  const double sum_order = 1.5e-13;
  EXPECT_NEAR(block_cp.mapped_solid_volume(), serial_cp.mapped_solid_volume(), sum_order * serial_cp.mapped_solid_volume());
  EXPECT_NEAR(block_cp.particle_volume(), serial_cp.particle_volume(), sum_order * serial_cp.particle_volume());
  EXPECT_NEAR(block_cp.fields().mixture_density, serial_cp.fields().mixture_density,
              sum_order * serial_cp.fields().mixture_density);
  // phi mapped by halo sums: round-off only
  EXPECT_LT(compare_fields(serial, block).eps, 1e-14);

  std::vector<Vec3> f_serial(all.n_owned), f_block(mine.n_owned);
  const double dt = 2e-5;
  for (int step = 0; step < 5; ++step) {
    serial_cp.step(view(all), serial, dt, f_serial);
    block_cp.step(view(mine), block, dt, f_block);
    const FieldErrors e = compare_fields(serial, block);
    if (world_rank() == 0) std::printf("step %d: |du| %.2e, |dp| %.2e, |deps| %.2e (relative)\n", step, e.u, e.p, e.eps);
    EXPECT_LT(e.u, 1e-11) << "step " << step;  // measured <= 9e-14 at 1-4 ranks
    EXPECT_LT(e.p, 5e-11) << "step " << step;  // rtol 1e-12, times the conditioning; measured <= 9e-13
    EXPECT_LT(e.eps, 1e-14) << "step " << step;
  }
  const Vec3 ms = serial.momentum(), mb = block.momentum();
  double fscale = 0.0;
  for (const Vec3& f : f_serial) fscale = std::max(fscale, cgcm::norm(f));
  std::vector<double> mine_f;
  for (std::size_t i = 0; i < mine.n_owned; ++i) mine_f.insert(mine_f.end(), {static_cast<double>(mine.id[i]), f_block[i].x, f_block[i].y, f_block[i].z});
  const std::vector<double> got = allgather(mine_f);
  ASSERT_EQ(got.size(), 4 * all.n_owned);  // every particle once
  double worst = 0.0;
  for (std::size_t k = 0; k < got.size(); k += 4) {
    const auto id = static_cast<std::size_t>(got[k]);
    worst = std::max(worst, cgcm::norm(Vec3{got[k + 1], got[k + 2], got[k + 3]} - f_serial[id]) / fscale);
  }
  if (world_rank() == 0) std::printf("particle forces: |df| %.2e of the largest\n", worst);
  EXPECT_LT(worst, 1e-11);  // measured <= 1e-14
  EXPECT_GT(fscale, 0.0);
  const double mscale = std::max({std::abs(ms[0]), std::abs(ms[1]), std::abs(ms[2]), 1e-30});
  for (std::size_t d = 0; d < 3; ++d) EXPECT_NEAR(mb[d], ms[d], 1e-9 * mscale);
}

// The whole CFD-DEM step (MpiHalo DEM + gas blocks) over 20 coupling intervals of 5 DEM
// steps, with collisions and migrations: positions, velocities and gas fields agree with the
// serial run to the solver tolerance, and gas + particle momentum is conserved to round-off.
TEST(GasBlock, CoupledRunMatchesTheSerialRunAndConservesMomentum) {
  Blocks s;
  const dem::SystemConfig cfg = dem_config(s.g);
  dem::System serial_dem(cfg, particles(s.g));
  gas::GasSolver serial_gas(s.g, gas_params());
  coupling::TwoWayCoupling serial_cp(s.g, {});
  coupling::CfdDemStep serial_loop(serial_dem, serial_gas, serial_cp, 5);

  auto halo = std::make_shared<MpiHalo>(s.dec, cfg.box);
  dem::Particles mine = particles(s.g);
  keep_owned(mine, *s.dec, cfg.box);
  dem::System block_dem(cfg, std::move(mine), halo);
  gas::GasSolver block_gas(s.g, gas_params(), s.dist);
  coupling::TwoWayCoupling block_cp(s.g, {}, s.dist);
  coupling::CfdDemStep block_loop(block_dem, block_gas, block_cp, 5);

  const Vec3 p0 = block_loop.total_momentum();
  double scale = 0.0, msum = 0.0;
  for (std::size_t i = 0; i < serial_dem.particles().n_owned; ++i) {
    scale += serial_dem.particles().mass[i] * cgcm::norm(serial_dem.particles().v[i]);
    msum += serial_dem.particles().mass[i];
  }
  const int intervals = 20;
  scale += msum * 9.81 * block_loop.gas_dt() * intervals;
  double drift = 0.0;
  for (int k = 0; k < intervals; ++k) {
    serial_loop.step();
    block_loop.step();
    const Vec3 p = block_loop.total_momentum();
    for (std::size_t d = 0; d < 3; ++d) drift = std::max(drift, std::abs(p[d] - p0[d]) / scale);
  }
  // the mean drive rho_bar g balances the weight over the whole box, so the total momentum holds
  EXPECT_LT(drift, 1e-12);
  EXPECT_GT(block_dem.rebuilds(), 1u);

  const FieldErrors e = compare_fields(serial_gas, block_gas);
  EXPECT_LT(e.u, 1e-11);  // measured <= 5e-14
  EXPECT_LT(e.p, 5e-11);  // measured <= 4e-12
  EXPECT_LT(e.eps, 1e-14);

  const dem::Particles& b = block_dem.particles();
  std::vector<double> mine_s;
  for (std::size_t i = 0; i < b.n_owned; ++i)
    mine_s.insert(mine_s.end(), {static_cast<double>(b.id[i]), b.x[i].x, b.x[i].y, b.x[i].z, b.v[i].x, b.v[i].y, b.v[i].z});
  const std::vector<double> got = allgather(mine_s);
  const dem::Particles& sp = serial_dem.particles();
  ASSERT_EQ(got.size(), 7 * sp.n_owned);
  std::map<std::uint32_t, std::size_t> at;
  for (std::size_t i = 0; i < sp.n_owned; ++i) at[sp.id[i]] = i;
  double vrms = 0.0;
  for (std::size_t i = 0; i < sp.n_owned; ++i) vrms += cgcm::dot(sp.v[i], sp.v[i]);
  vrms = std::sqrt(vrms / static_cast<double>(sp.n_owned));
  double dx = 0.0, dv = 0.0;
  for (std::size_t k = 0; k < got.size(); k += 7) {
    const std::size_t i = at.at(static_cast<std::uint32_t>(got[k]));
    const Vec3 x{got[k + 1], got[k + 2], got[k + 3]}, v{got[k + 4], got[k + 5], got[k + 6]};
    dx = std::max(dx, cgcm::norm(cfg.box.minimum_image(x, sp.x[i])) / cfg.box.length[2]);
    dv = std::max(dv, cgcm::norm(v - sp.v[i]) / vrms);
  }
  if (world_rank() == 0)
    std::printf("after %d intervals (%llu rebuilds): |du| %.2e, |dp| %.2e, |deps| %.2e, |dx| %.2e of L, |dv| %.2e of v_rms, "
                "momentum drift %.2e\n", intervals, static_cast<unsigned long long>(block_dem.rebuilds()), e.u, e.p, e.eps, dx,
                dv, drift);
  EXPECT_LT(dx, 1e-14);  // measured 1.2e-16
  EXPECT_LT(dv, 1e-12);  // measured <= 4e-15
}

// A rank's block must be at least as thick as the mapping's ghost layers (kBlockLayers): with
// 2n - 1 cells along z over n ranks the first block is one cell thick at every n (one rank: the
// whole grid is one cell, fewer than the layers it wraps), and every rank refuses.
TEST(GasBlock, BlocksThinnerThanTheMappingLayersAreRefused) {
  const int n = world_size();
  const gas::Grid g(4, 4, 2 * n - 1, 3.0 * kD);
  const Decomposition dec(MPI_COMM_WORLD, Vec3{g.length(0), g.length(1), g.length(2)}, std::array<int, 3>{1, 1, n},
                          g.dims());
  ASSERT_EQ(dec.cell_plane(2, 1), 1);  // the first block: one cell
  const auto dist = std::make_shared<const GasDistribution>(dec);
  EXPECT_THROW(coupling::TwoWayCoupling(g, {}, dist), std::invalid_argument);
}

}  // namespace
}  // namespace cgcm::parallel
