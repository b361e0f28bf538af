// The distributed hypre pressure solver (solver/parallel/hypre_pressure.hpp), run at 1, 2,
// 3 and 4 ranks. Every rank also runs the serial gas::PressureSolver on the whole grid
// (affordable in a test) and compares with the gathered distributed result. Outcomes are
// reduced over the ranks before any EXPECT, so that no rank skips a collective.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "solver/gas/pressure_solver.hpp"
#include "tests/gas/random_fields.hpp"
#include "solver/parallel/decomposition.hpp"
#include "solver/parallel/hypre_pressure.hpp"
#include "tests/parallel/mpi_test_util.hpp"

namespace cgcm::parallel {
namespace {

using test::max_over_ranks, test::world_rank, test::world_size;

Vec3 box_of(const gas::Grid& g) { return {g.length(0), g.length(1), g.length(2)}; }

// A smooth positive face coefficient with max/min = ratio: c = c_min ratio^s, s in [0, 1]
// a normalised sum of a few random low Fourier modes (same on every rank: fixed seed).
gas::FaceField smooth_random_coefficient(const gas::Grid& g, double c_min, double ratio, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  struct Mode {
    int k[3];
    double phase, amp;
  };
  std::vector<Mode> modes;
  for (int m = 0; m < 6; ++m)
    modes.push_back({{static_cast<int>(u(rng) * 3), static_cast<int>(u(rng) * 3), static_cast<int>(u(rng) * 3)},
                     2.0 * std::numbers::pi * u(rng),
                     0.5 + u(rng)});
  gas::FaceField c = gas::make_face_field(g);
  for (int d = 0; d < 3; ++d) {
    auto& cd = c[static_cast<std::size_t>(d)];
    for (int k = 0; k < g.n(2); ++k)
      for (int j = 0; j < g.n(1); ++j)
        for (int i = 0; i < g.n(0); ++i) {
          const Vec3 x = g.node(d, i, j, k);
          double s = 0.0;
          for (const Mode& md : modes)
            s += md.amp * std::sin(2.0 * std::numbers::pi *
                                       (md.k[0] * x[0] / g.length(0) + md.k[1] * x[1] / g.length(1) +
                                        md.k[2] * x[2] / g.length(2)) +
                                   md.phase);
          cd[g.index(i, j, k)] = s;
        }
  }
  double lo = 1e300, hi = -1e300;
  for (const auto& cd : c)
    for (double v : cd) lo = std::min(lo, v), hi = std::max(hi, v);
  for (auto& cd : c)
    for (double& v : cd) v = c_min * std::pow(ratio, (v - lo) / (hi - lo));
  return c;
}

using gas::testing::random_zero_mean;

// The global field from every rank's block (the blocks are disjoint, so a sum assembles it).
std::vector<double> gather(const gas::Grid& g, const LocalBlock& blk, const std::vector<double>& local) {
  std::vector<double> mine(g.cells(), 0.0), all(g.cells(), 0.0);
  for (int k = 0; k < blk.n[2]; ++k)
    for (int j = 0; j < blk.n[1]; ++j)
      for (int i = 0; i < blk.n[0]; ++i)
        mine[g.index(blk.lo[0] + i, blk.lo[1] + j, blk.lo[2] + k)] = local[blk.index(i, j, k)];
  MPI_Allreduce(mine.data(), all.data(), static_cast<int>(all.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return all;
}

double max_abs(const std::vector<double>& a) {
  double m = 0.0;
  for (double v : a) m = std::max(m, std::abs(v));
  return m;
}

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

double norm2(const std::vector<double>& a) {
  double s = 0.0;
  for (double v : a) s += v * v;
  return std::sqrt(s);
}

struct Comparison {
  double solution_error = 0.0;  // |p_mpi - p_serial|_inf / |p_serial|_inf
  double mean = 0.0;            // |mean(p_mpi)| / |p_serial|_inf
  double true_residual = 0.0;   // ||b - L p_mpi||_2 (serial operator) / (rtol ||b||_2)
  double reported_residual = 0.0;
  int iterations = 0, serial_iterations = 0;
};

// Solve on grid g, decomposed over the world's ranks with processor grid `procs` ({0, 0, 0}:
// choose_grid), in parallel and serially; compare on every rank.
Comparison solve_and_compare(const gas::Grid& g, std::array<int, 3> procs, double rtol) {
  const Decomposition dec(MPI_COMM_WORLD, box_of(g), procs, g.dims());
  const gas::PressureSolverParams params{rtol, 0.0, 500};
  HyprePressureSolver solver(dec, g, params);
  const LocalBlock& blk = solver.block();

  const gas::FaceField c = smooth_random_coefficient(g, 0.1, 10.0, 11);
  const std::vector<double> b = random_zero_mean(g.cells(), 12);

  gas::PressureSolver serial(g, params);
  std::vector<double> p_serial(g.cells(), 0.0);
  const auto st_serial = serial.solve(c, b, p_serial);

  std::vector<double> p_local(blk.cells(), 0.0);
  const auto st = solver.solve(blk.extract(g, c), blk.extract(g, b), p_local);
  const std::vector<double> p = gather(g, blk, p_local);

  Comparison out;
  const double scale = max_abs(p_serial);
  out.solution_error = max_abs_diff(p, p_serial) / scale;
  double m = 0.0;
  for (double v : p) m += v;
  out.mean = std::abs(m / static_cast<double>(p.size())) / scale;
  std::vector<double> lp(g.cells()), r(g.cells());
  serial.apply(c, p, lp);
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = b[i] - lp[i];
  out.true_residual = norm2(r) / (rtol * norm2(b));
  out.reported_residual = st.residual / (rtol * st.rhs_norm);
  out.iterations = st.iterations;
  out.serial_iterations = st_serial.iterations;
  return out;
}

// (a) + (c): the distributed solution is the serial one to within the tolerance; it has
// zero mean, and its true residual (with the serial operator) meets the stopping rule.
// Bound: both solutions have residuals below rtol ||b||, so they differ by at most
// 2 rtol ||L^+|| ||b|| (||L^+|| ||b|| / ||p|| <= cond(L), ~1e3 here); measured:
// |dp|_inf / |p|_inf = 2.6 rtol at rtol = 1e-8, the same at 1 to 4 ranks (hypre's cycle
// does not depend on the decomposition), so the test allows 5 rtol.
TEST(HyprePressure, MatchesSerialSolverOnVariableCoefficients) {
  const gas::Grid g(12, 10, 16, 0.003);
  const double rtol = 1e-8;
  const Comparison cmp = solve_and_compare(g, {0, 0, 0}, rtol);
  const double err = max_over_ranks(cmp.solution_error), mean = max_over_ranks(cmp.mean), res = max_over_ranks(cmp.true_residual);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf("  [np %d] |dp|_inf/|p|_inf = %.2e, |mean p|/|p|_inf = %.2e, ||r||/(rtol||b||) = %.3f, "
                "iterations hypre %d, serial %d\n",
                world_size(), err, mean, res, cmp.iterations, cmp.serial_iterations);
  EXPECT_LE(err, 5.0 * rtol);
  EXPECT_LE(mean, 1e-13);
  EXPECT_LE(res, 1.0 + 1e-6);
  EXPECT_NEAR(cmp.reported_residual, cmp.true_residual, 1e-6 * cmp.true_residual + 1e-9);
  EXPECT_LE(cmp.iterations, 30);
}

// (b): the distributed operator is the serial one, entry for entry.
TEST(HyprePressure, ApplyMatchesSerialOperator) {
  const gas::Grid g(12, 10, 16, 0.003);
  const Decomposition dec(MPI_COMM_WORLD, box_of(g), {0, 0, 0}, g.dims());
  HyprePressureSolver solver(dec, g);
  const LocalBlock& blk = solver.block();
  const gas::FaceField c = smooth_random_coefficient(g, 0.1, 10.0, 21);
  const std::vector<double> x = random_zero_mean(g.cells(), 22);

  gas::PressureSolver serial(g);
  std::vector<double> y_serial(g.cells());
  serial.apply(c, x, y_serial);
  std::vector<double> y_local(blk.cells());
  solver.apply(blk.extract(g, c), blk.extract(g, x), y_local);
  const std::vector<double> y = gather(g, blk, y_local);
  const double err = max_over_ranks(max_abs_diff(y, y_serial) / max_abs(y_serial));
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) std::printf("  [np %d] |Lx_mpi - Lx_serial|_inf / |Lx|_inf = %.2e\n", world_size(), err);
  EXPECT_LE(err, 1e-13);
}

// (d): blocks one cell thick (nz = ranks + 1 cells over ranks processes along z gives
// layers 1, 1, ..., 2; the same along x), with warm starts and a tight tolerance.
TEST(HyprePressure, SingleCellLayersPerRank) {
  const int n = world_size();
  const double rtol = 1e-10;
  const Comparison along_z = solve_and_compare(gas::Grid(6, 4, n + 1, 0.003), {1, 1, n}, rtol);
  const Comparison along_x = solve_and_compare(gas::Grid(n + 1, 5, 4, 0.003), {n, 1, 1}, rtol);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const double ez = max_over_ranks(along_z.solution_error), ex = max_over_ranks(along_x.solution_error);
  if (rank == 0)
    std::printf("  [np %d] single layers: |dp|_inf/|p|_inf = %.2e (z), %.2e (x); iterations %d, %d\n", n, ez, ex,
                along_z.iterations, along_x.iterations);
  EXPECT_LE(ez, 5.0 * rtol);
  EXPECT_LE(ex, 5.0 * rtol);
  EXPECT_LE(max_over_ranks(along_z.true_residual), 1.0 + 1e-6);
  EXPECT_LE(max_over_ranks(along_x.true_residual), 1.0 + 1e-6);
  EXPECT_LE(max_over_ranks(along_z.mean), 1e-13);
  EXPECT_LE(max_over_ranks(along_x.mean), 1e-13);
}

// (c, continued): a right-hand side with a mean and a warm start with a mean are
// projected; repeated solves with the same c reuse the setup.
TEST(HyprePressure, RemovesMeansAndReusesSetup) {
  const gas::Grid g(8, 8, 12, 0.003);
  const Decomposition dec(MPI_COMM_WORLD, box_of(g), {0, 0, 0}, g.dims());
  const gas::PressureSolverParams params{1e-10, 0.0, 200};
  HyprePressureSolver solver(dec, g, params);
  const LocalBlock& blk = solver.block();
  const gas::FaceField c = smooth_random_coefficient(g, 0.5, 5.0, 31);
  const std::vector<double> p_exact = random_zero_mean(g.cells(), 32);
  gas::PressureSolver serial(g, params);
  std::vector<double> b(g.cells());
  serial.apply(c, p_exact, b);
  for (double& v : b) v += 7.0;
  const gas::FaceField c_local = blk.extract(g, c);

  std::vector<double> p_local(blk.cells(), 3.0);
  solver.solve(c_local, blk.extract(g, b), p_local);
  EXPECT_EQ(solver.setups(), 1);
  const std::vector<double> p = gather(g, blk, p_local);
  double m = 0.0;
  for (double v : p) m += v;
  EXPECT_NEAR(m / static_cast<double>(p.size()), 0.0, 1e-13 * max_abs(p_exact));
  EXPECT_LE(max_over_ranks(max_abs_diff(p, p_exact) / max_abs(p_exact)), 1e-7);

  // the same c again: no setup; the converged p as a warm start needs no iteration
  const auto st = solver.solve(c_local, blk.extract(g, b), p_local);
  EXPECT_EQ(solver.setups(), 1);
  EXPECT_EQ(st.iterations, 0);
}

// A new c keeps the PFMG hierarchy of the first (the projection's coefficients change little
// per gas step): a 5 % change is solved to the tolerance with no new hierarchy; a c far from
// it needs many more iterations, and the next change rebuilds the hierarchy, after which the
// iterations drop back. Every solution meets the stopping rule with the serial operator.
TEST(HyprePressure, ReusesTheHierarchyWhileItServes) {
  const gas::Grid g(12, 10, 16, 0.003);
  const Decomposition dec(MPI_COMM_WORLD, box_of(g), {0, 0, 0}, g.dims());
  const double rtol = 1e-9;
  const gas::PressureSolverParams params{rtol, 0.0, 500};
  HyprePressureSolver solver(dec, g, params);
  const LocalBlock& blk = solver.block();
  gas::PressureSolver serial(g, params);
  const std::vector<double> b = random_zero_mean(g.cells(), 41);
  auto solve = [&](const gas::FaceField& c) {
    std::vector<double> p_local(blk.cells(), 0.0);
    const auto st = solver.solve(blk.extract(g, c), blk.extract(g, b), p_local);
    const std::vector<double> p = gather(g, blk, p_local);
    std::vector<double> lp(g.cells()), r(g.cells());
    serial.apply(c, p, lp);
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = b[i] - lp[i];
    EXPECT_LE(max_over_ranks(norm2(r)), 1.01 * rtol * norm2(b));
    return st.iterations;
  };
  const gas::FaceField c1 = smooth_random_coefficient(g, 0.1, 10.0, 42);
  gas::FaceField c2 = c1;
  const gas::FaceField wiggle = smooth_random_coefficient(g, 1.0, 1.1, 43);  // in [1, 1.1)
  for (std::size_t d = 0; d < 3; ++d)
    for (std::size_t i = 0; i < c2[d].size(); ++i) c2[d][i] *= wiggle[d][i];
  const int it1 = solve(c1), it2 = solve(c2);
  EXPECT_EQ(solver.setups(), 2);
  EXPECT_EQ(solver.hierarchies(), 1);
  EXPECT_LE(it2, it1 + 4);
  const gas::FaceField far = smooth_random_coefficient(g, 0.01, 1000.0, 44);
  const int it_far = solve(far);  // on c1's hierarchy
  EXPECT_GT(it_far, it1 + std::max(4, it1 / 2));
  EXPECT_EQ(solver.hierarchies(), 1);
  gas::FaceField far2 = far;
  for (std::size_t d = 0; d < 3; ++d)
    for (std::size_t i = 0; i < far2[d].size(); ++i) far2[d][i] *= wiggle[d][i];
  const int it_far2 = solve(far2);  // the grown count rebuilt the hierarchy for this c
  EXPECT_EQ(solver.hierarchies(), 2);
  EXPECT_LT(it_far2, it_far);
  if (world_rank() == 0)
    std::printf("iterations: c1 %d, 5 %% change %d, far c on the old hierarchy %d, rebuilt %d\n", it1, it2, it_far, it_far2);
}

// (e): a non-positive coefficient on one rank only: every rank throws std::invalid_argument
// (no rank is left waiting in a collective), and the solver still works afterwards.
TEST(HyprePressure, RejectsNonPositiveCoefficientOnEveryRank) {
  const gas::Grid g(8, 6, 8, 0.003);
  const Decomposition dec(MPI_COMM_WORLD, box_of(g), {0, 0, 0}, g.dims());
  HyprePressureSolver solver(dec, g);
  const LocalBlock& blk = solver.block();
  gas::FaceField c = gas::make_face_field(g, 1.0);
  gas::FaceField c_local = blk.extract(g, c);
  if (dec.rank() == dec.size() - 1) c_local[1][blk.cells() / 2] = 0.0;
  const std::vector<double> b = blk.extract(g, random_zero_mean(g.cells(), 41));
  std::vector<double> p(blk.cells(), 0.0), y(blk.cells());
  int threw = 0, threw_apply = 0;
  try {
    solver.solve(c_local, b, p);
  } catch (const std::invalid_argument&) {
    threw = 1;
  }
  try {
    solver.apply(c_local, b, y);
  } catch (const std::invalid_argument&) {
    threw_apply = 1;
  }
  int all[2] = {0, 0}, mine[2] = {threw, threw_apply};
  MPI_Allreduce(mine, all, 2, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  EXPECT_EQ(all[0], 1);
  EXPECT_EQ(all[1], 1);

  c_local = blk.extract(g, c);
  const auto st = solver.solve(c_local, b, p);
  EXPECT_LE(max_over_ranks(st.residual / (solver.params().rtol * st.rhs_norm)), 1.0);
}

}  // namespace
}  // namespace cgcm::parallel
