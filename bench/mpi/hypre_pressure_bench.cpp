// Pressure solve cost, serial FFT-preconditioned CG (gas::PressureSolver) against hypre
// PCG + PFMG (parallel::HyprePressureSolver) at 1 rank and at all ranks of the run, on the
// workstation scene's gas grid (8 x 8 x 32 cells: 24 x 24 x 96 d at 3 d cells) and the
// paper's (80 x 80 x 320). Same c (smooth random, max/min = 10) and b (random, zero mean)
// for every solver; p starts from zero each solve. Rows at 1 rank run on rank 0 alone
// (the other ranks wait in a barrier) so that all rows come from one run and their ratios
// share the machine's state. Times: setup = plans / matrix + PFMG hierarchy, solve = the
// best of `reps` solves (seconds, maximum over ranks).
// Each hypre row is followed by a line `hypre {json}`: grid, ranks, process grid, iterations,
// setup and solve times, and the MPI traffic of its last solve per rank (maximum over ranks),
// counted through the profiling interface (bench/mpi/mpi_counter.hpp): hypre's own
// point-to-point messages and bytes (sends to the rank itself apart) and allreduces, and the
// wrapper's (HyprePressureSolver: its allreduces and the upper-face Sendrecvs of assembly).
//   mpiexec -n 2 build/bench/programs/bench_hypre_pressure [--small-only]
//       [--grids NXxNYxNZ[:REPS],...] [--rtol R] [--no-serial] [--proc-grid PX,PY,PZ]
// --grids replaces the two default grids; --no-serial skips the serial FFT-PCG row (large
// grids); bench/mpi/coupled_model.py runs it for the iterations and cost per iteration.
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "bench/mpi/mpi_counter.hpp"
#include "solver/gas/pressure_solver.hpp"
#include "tests/gas/random_fields.hpp"
#include "solver/parallel/decomposition.hpp"
#include "solver/parallel/hypre_pressure.hpp"

namespace {

using namespace cgcm;

gas::FaceField smooth_coefficient(const gas::Grid& g, double c_min, double ratio) {
  gas::FaceField c = gas::make_face_field(g);
  const double two_pi = 2.0 * std::numbers::pi;
  for (int d = 0; d < 3; ++d)
    for (int k = 0; k < g.n(2); ++k)
      for (int j = 0; j < g.n(1); ++j)
        for (int i = 0; i < g.n(0); ++i) {
          const Vec3 x = g.node(d, i, j, k);
          const double s = std::sin(two_pi * x[0] / g.length(0) + 0.4) * std::cos(two_pi * x[1] / g.length(1)) *
                           std::sin(2.0 * two_pi * x[2] / g.length(2) + 0.3);  // in [-1, 1]
          c[static_cast<std::size_t>(d)][g.index(i, j, k)] = c_min * std::pow(ratio, 0.5 * (1.0 + s));
        }
  return c;
}

using cgcm::gas::testing::random_zero_mean;

struct Row {
  const char* method;
  int ranks;
  int iterations;
  double setup, solve;
  std::array<int, 3> grid{1, 1, 1};
  std::vector<double> traffic;  // of the last solve, this rank (see kTrafficNames)
};

constexpr const char* kTrafficNames[] = {"hypre_messages", "hypre_bytes", "hypre_self_messages", "hypre_self_bytes",
                                         "hypre_allreduces", "hypre_other_collectives", "wrapper_messages",
                                         "wrapper_bytes", "wrapper_self_messages", "own_allreduces"};

std::vector<double> traffic_now() {
  const mpi_counter::Counts& c = mpi_counter::counts();
  return {static_cast<double>(c.hypre.p2p.messages), static_cast<double>(c.hypre.p2p.bytes),
          static_cast<double>(c.hypre.p2p.self_messages), static_cast<double>(c.hypre.p2p.self_bytes),
          static_cast<double>(c.hypre.allreduces), static_cast<double>(c.hypre.other_collectives),
          static_cast<double>(c.hypre_wrapper.messages), static_cast<double>(c.hypre_wrapper.bytes),
          static_cast<double>(c.hypre_wrapper.self_messages), static_cast<double>(c.own.allreduces)};
}

Row run_serial(const gas::Grid& g, const gas::FaceField& c, const std::vector<double>& b, double rtol, int reps) {
  const double t0 = MPI_Wtime();
  gas::PressureSolver s(g, {rtol, 0.0, 1000});
  const double setup = MPI_Wtime() - t0;
  double best = std::numeric_limits<double>::infinity();
  int it = 0;
  std::vector<double> p(g.cells());
  for (int r = 0; r < reps; ++r) {
    std::fill(p.begin(), p.end(), 0.0);
    const double t1 = MPI_Wtime();
    it = s.solve(c, b, p).iterations;
    best = std::min(best, MPI_Wtime() - t1);
  }
  return {"FFT-PCG (serial)", 1, it, setup, best, {1, 1, 1}, {}};
}

Row run_hypre(MPI_Comm comm, const gas::Grid& g, const gas::FaceField& c, const std::vector<double>& b, double rtol,
              int reps, std::array<int, 3> proc_grid = {0, 0, 0}) {
  const Vec3 box{g.length(0), g.length(1), g.length(2)};
  const parallel::Decomposition dec(comm, box, proc_grid, g.dims());
  const double t0 = MPI_Wtime();
  parallel::HyprePressureSolver s(dec, g, {rtol, 0.0, 1000});
  const double construct = MPI_Wtime() - t0;
  const auto& blk = s.block();
  const gas::FaceField c_local = blk.extract(g, c);
  const std::vector<double> b_local = blk.extract(g, b);
  std::vector<double> p(blk.cells());
  double setup = 0.0, best = std::numeric_limits<double>::infinity();
  int it = 0;
  std::vector<double> traffic;
  for (int r = 0; r < reps; ++r) {
    std::fill(p.begin(), p.end(), 0.0);
    const std::vector<double> before = traffic_now();
    it = s.solve(c_local, b_local, p).iterations;
    traffic = traffic_now();
    for (std::size_t i = 0; i < traffic.size(); ++i) traffic[i] -= before[i];
    if (r == 0) setup = construct + s.last_timing().setup;  // later solves reuse the setup
    best = std::min(best, s.last_timing().solve);
  }
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  return {"hypre PCG+PFMG", ranks, it, setup, best, dec.grid(), traffic};
}

void print(const gas::Grid& g, const Row& r, double serial_solve) {
  std::printf("%4d x %3d x %3d  %-17s %5d %6d %11.4f %11.4f %9.2f\n", g.n(0), g.n(1), g.n(2), r.method, r.ranks,
              r.iterations, r.setup, r.solve, r.solve / serial_solve);
}

// `hypre {json}` after a hypre row (traffic: maximum over the ranks of comm; collective on comm).
void print_json(MPI_Comm comm, const gas::Grid& g, const Row& r, double rtol) {
  std::vector<double> mx(r.traffic.size());
  MPI_Reduce(r.traffic.data(), mx.data(), static_cast<int>(mx.size()), MPI_DOUBLE, MPI_MAX, 0, comm);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank != 0) return;
  std::string j = "{\"cells\": [" + std::to_string(g.n(0)) + ", " + std::to_string(g.n(1)) + ", " + std::to_string(g.n(2)) +
                  "], \"ranks\": " + std::to_string(r.ranks) + ", \"grid\": [" + std::to_string(r.grid[0]) + ", " +
                  std::to_string(r.grid[1]) + ", " + std::to_string(r.grid[2]) + "], \"iterations\": " + std::to_string(r.iterations);
  char buf[128];
  std::snprintf(buf, sizeof buf, ", \"rtol\": %.3g, \"setup_s\": %.6g, \"solve_s\": %.6g", rtol, r.setup, r.solve);
  j += buf;
  for (std::size_t i = 0; i < mx.size(); ++i) {
    std::snprintf(buf, sizeof buf, ", \"%s\": %.10g", kTrafficNames[i], mx[i]);
    j += buf;
  }
  std::printf("hypre %s}\n", j.c_str());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  bool small_only = false, serial_rows = true;
  std::array<int, 3> proc_grid{0, 0, 0};
  double rtol = 1e-8;
  std::vector<std::array<int, 4>> grids;
  for (int a = 1; a < argc; ++a) {
    if (std::strcmp(argv[a], "--small-only") == 0) small_only = true;
    else if (std::strcmp(argv[a], "--no-serial") == 0) serial_rows = false;
    else if (std::strcmp(argv[a], "--rtol") == 0 && a + 1 < argc) rtol = std::atof(argv[++a]);
    else if (std::strcmp(argv[a], "--proc-grid") == 0 && a + 1 < argc)
      std::sscanf(argv[++a], "%d,%d,%d", &proc_grid[0], &proc_grid[1], &proc_grid[2]);
    else if (std::strcmp(argv[a], "--grids") == 0 && a + 1 < argc) {
      std::string list = argv[++a];
      std::size_t at = 0;
      while (at < list.size()) {
        const std::size_t end = std::min(list.find(',', at), list.size());
        std::array<int, 4> cs{0, 0, 0, 3};
        if (std::sscanf(list.substr(at, end - at).c_str(), "%dx%dx%d:%d", &cs[0], &cs[1], &cs[2], &cs[3]) < 3) {
          if (rank == 0) std::fprintf(stderr, "--grids NXxNYxNZ[:REPS],...\n");
          MPI_Finalize();
          return 2;
        }
        grids.push_back(cs);
        at = end + 1;
      }
    }
  }
  const double h = 3.0 * 75e-6;  // 3 d cells, d = 75 um
  if (rank == 0)
    std::printf("rtol %.0e, c max/min = 10, p0 = 0; solve/FFT = solve time over the serial FFT-PCG's\n"
                "        grid      method            ranks  iters   setup [s]   solve [s] solve/FFT\n",
                rtol);
  std::vector<std::array<int, 4>> cases{{8, 8, 32, 50}};
  if (!small_only) cases.push_back({80, 80, 320, 3});
  if (!grids.empty()) cases = grids;
  for (const auto& cs : cases) {
    const gas::Grid g(cs[0], cs[1], cs[2], h);
    const gas::FaceField c = smooth_coefficient(g, 1.0, 10.0);
    const std::vector<double> b = random_zero_mean(g.cells(), 7);
    const int reps = cs[3];
    // rank 0 alone: the serial solver and hypre on one rank
    Row serial{}, one{};
    if (rank == 0) {
      if (serial_rows) serial = run_serial(g, c, b, rtol, reps);
      one = run_hypre(MPI_COMM_SELF, g, c, b, rtol, reps);
      if (!serial_rows) serial.solve = std::numeric_limits<double>::quiet_NaN();
      if (serial_rows) print(g, serial, serial.solve);
      print(g, one, serial.solve);
      std::fflush(stdout);
      print_json(MPI_COMM_SELF, g, one, rtol);
    }
    MPI_Barrier(MPI_COMM_WORLD);
    if (size > 1) {
      const Row all = run_hypre(MPI_COMM_WORLD, g, c, b, rtol, reps, proc_grid);
      print_json(MPI_COMM_WORLD, g, all, rtol);
      if (rank == 0) {
        print(g, all, serial.solve);
        std::printf("%28s hypre %d ranks / 1 rank: solve %.2f, setup %.2f\n", "", size, all.solve / one.solve,
                    all.setup / one.setup);
        std::fflush(stdout);
      }
    }
  }
  MPI_Finalize();
  return 0;
}
