// A scene's Simulation stepped for a fixed number of advances (coupling intervals, or DEM
// steps without gas) through the interface `cgcm run` uses, serially or over the
// decomposition (parallel::distribute) under mpiexec; bench/mpi_scaling.sh drives it.
//   [mpiexec -n N] coupled_scene SCENE.toml ADVANCES [warm-up ADVANCES=2] [--set KEY=VALUE ...]
//   [--grid NX,NY,NZ]  the process grid (default: Decomposition's choose_grid)
// Serial (no mpiexec, N = 1) uses simulation::Simulation itself (FFT-PCG pressure, no halo);
// under mpiexec every N >= 1 runs distributed (hypre, MpiHalo). Prints the timed loop's
// particle-steps/s and the CfdDemStep cost split (max over ranks), one line each; distributed
// with a gas, a last line `cells {json}`: the timed loop's traffic per gas step, mean and max
// over ranks (bench/mpi/coupled_model.py checks it against its model): the gas cells' halos
// by layer count (CellHalo counters through GasDistribution::cell_traffic), the gas
// distribution's reductions, the DEM halo (MpiHalo::traffic()), the pressure iterations, and
// every MPI call counted through the profiling interface (bench/mpi/mpi_counter.hpp: hypre's
// own messages and allreduces, and cgcm's sends by tag as a cross-check of the counters).
#include <mpi.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "bench/mpi/mpi_counter.hpp"
#include "solver/parallel/distributed_simulation.hpp"
#include "solver/scene/scene_reader.hpp"
#include "solver/simulation/simulation.hpp"

namespace {

// The counters at one moment (cumulative): the values print_cells reports, in one order.
struct Snapshot {
  std::vector<std::string> names;
  std::vector<double> values;
  void add(const std::string& n, double v) {
    names.push_back(n);
    values.push_back(v);
  }
};

void add_p2p(Snapshot& s, const std::string& n, const mpi_counter::P2p& p) {
  s.add(n + "_messages", static_cast<double>(p.messages));
  s.add(n + "_bytes", static_cast<double>(p.bytes));
  s.add(n + "_self_messages", static_cast<double>(p.self_messages));
  s.add(n + "_self_bytes", static_cast<double>(p.self_bytes));
}

Snapshot snapshot(const cgcm::parallel::DistributedSimulation& dist, cgcm::simulation::Simulation& sim) {
  Snapshot s;
  s.add("dem_steps", static_cast<double>(sim.dem().steps()));
  const auto* drv = sim.gas_driver();
  s.add("gas_steps", drv ? static_cast<double>(drv->cost().gas_steps) : 0.0);
  s.add("pressure_iterations", drv ? static_cast<double>(drv->cost().pressure_iterations) : 0.0);
  if (dist.gas) {
    for (int layers : {1, 2}) {
      const cgcm::parallel::CellHaloTraffic t = dist.gas->cell_traffic(layers);
      const std::string n = "layers" + std::to_string(layers) + "_";
      s.add(n + "fills", static_cast<double>(t.fills));
      s.add(n + "sums", static_cast<double>(t.sums));
      s.add(n + "messages", static_cast<double>(t.messages));
      s.add(n + "bytes", static_cast<double>(t.bytes));
      s.add(n + "local_wraps", static_cast<double>(t.local_wraps));
      s.add(n + "local_bytes", static_cast<double>(t.local_bytes));
    }
    s.add("gas_reductions", static_cast<double>(dist.gas->reductions()));
  }
  if (dist.halo) {
    s.add("dem_halo_messages", static_cast<double>(dist.halo->traffic().messages));
    s.add("dem_halo_bytes", static_cast<double>(dist.halo->traffic().bytes));
  }
  const mpi_counter::Counts& c = mpi_counter::counts();
  add_p2p(s, "pmpi_hypre", c.hypre.p2p);
  s.add("pmpi_hypre_allreduces", static_cast<double>(c.hypre.allreduces));
  s.add("pmpi_hypre_allreduce_bytes", static_cast<double>(c.hypre.allreduce_bytes));
  s.add("pmpi_hypre_other_collectives", static_cast<double>(c.hypre.other_collectives));
  s.add("pmpi_hypre_persistent_inits", static_cast<double>(c.hypre.persistent_inits));
  add_p2p(s, "pmpi_cell_halo", c.cell_halo);
  add_p2p(s, "pmpi_dem_halo", c.dem_halo);
  add_p2p(s, "pmpi_hypre_wrapper", c.hypre_wrapper);
  add_p2p(s, "pmpi_other_tag", c.other_tag);
  s.add("pmpi_own_allreduces", static_cast<double>(c.own.allreduces));
  s.add("pmpi_own_other_collectives", static_cast<double>(c.own.other_collectives));
  return s;
}

// `cells {json}`: per gas step of the timed loop, mean and max over ranks, and the grid and
// blocks (the first rank's block, and the largest block's cell count).
void print_cells(const cgcm::parallel::DistributedSimulation& dist, const Snapshot& s0, const Snapshot& s1, int ranks,
                 int rank) {
  const std::size_t n = s0.values.size();
  std::vector<double> d(n), sum(n), mx(n);
  for (std::size_t i = 0; i < n; ++i) d[i] = s1.values[i] - s0.values[i];
  // the reductions below are counted too, but after the snapshot
  MPI_Reduce(d.data(), sum.data(), static_cast<int>(n), MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  MPI_Reduce(d.data(), mx.data(), static_cast<int>(n), MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
  const cgcm::parallel::Decomposition& dec = *dist.decomposition;
  std::array<int, 3> blk{};
  for (int a = 0; a < 3; ++a) blk[a] = dec.cell_range(a)[1] - dec.cell_range(a)[0];
  double cells = static_cast<double>(blk[0]) * blk[1] * blk[2], cells_max = 0.0;
  MPI_Reduce(&cells, &cells_max, 1, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
  if (rank != 0) return;
  const double g = std::max(1.0, d[1]);  // gas steps of the timed loop (every rank the same)
  std::string j = "{\"ranks\": " + std::to_string(ranks) + ", \"grid\": [" + std::to_string(dec.grid()[0]) + ", " +
                  std::to_string(dec.grid()[1]) + ", " + std::to_string(dec.grid()[2]) + "], \"cells\": [" +
                  std::to_string(dec.cells()[0]) + ", " + std::to_string(dec.cells()[1]) + ", " +
                  std::to_string(dec.cells()[2]) + "], \"block_rank0\": [" + std::to_string(blk[0]) + ", " +
                  std::to_string(blk[1]) + ", " + std::to_string(blk[2]) + "], \"block_cells_max\": " +
                  std::to_string(static_cast<long>(cells_max)) + ", \"gas_steps\": " + std::to_string(static_cast<long>(g)) +
                  ", \"per_gas_step\": {";
  char buf[256];
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%s\"%s\": {\"mean\": %.10g, \"max\": %.10g}", i ? ", " : "", s0.names[i].c_str(),
                  sum[i] / ranks / g, mx[i] / g);
    j += buf;
  }
  j += "}}";
  std::printf("cells %s\n", j.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  if (argc < 3) {
    if (rank == 0) std::fprintf(stderr, "usage: %s SCENE.toml ADVANCES [WARMUP] [--set KEY=VALUE ...]\n", argv[0]);
    MPI_Finalize();
    return 2;
  }
  const long advances = std::atol(argv[2]);
  long warmup = 2;
  std::vector<std::string> sets;
  std::array<int, 3> grid{0, 0, 0};
  for (int a = 3; a < argc; ++a) {
    const std::string s = argv[a];
    if (s == "--set" && a + 1 < argc) sets.emplace_back(argv[++a]);
    else if (s == "--grid" && a + 1 < argc) {
      if (std::sscanf(argv[++a], "%d,%d,%d", &grid[0], &grid[1], &grid[2]) != 3) {
        if (rank == 0) std::fprintf(stderr, "--grid NX,NY,NZ\n");
        MPI_Finalize();
        return 2;
      }
    } else warmup = std::atol(argv[a]);
  }
  const bool distributed = std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr;
  const cgcm::scene::Scene scene = cgcm::scene::read_scene(argv[1], sets);
  std::unique_ptr<cgcm::simulation::Simulation> serial;
  cgcm::parallel::DistributedSimulation dist;
  if (distributed) dist = cgcm::parallel::distribute(scene, MPI_COMM_WORLD, grid);
  else serial = std::make_unique<cgcm::simulation::Simulation>(scene);
  cgcm::simulation::Simulation& sim = distributed ? *dist.simulation : *serial;
  for (long k = 0; k < warmup; ++k) sim.advance();
  const cgcm::coupling::CouplingCost before = sim.gas_driver() ? sim.gas_driver()->cost() : cgcm::coupling::CouplingCost{};
  const std::uint64_t steps0 = sim.dem().steps();
  MPI_Barrier(MPI_COMM_WORLD);
  const Snapshot s0 = snapshot(dist, sim);
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < advances; ++k) sim.advance();
  const Snapshot s1 = snapshot(dist, sim);
  MPI_Barrier(MPI_COMM_WORLD);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double n_local = static_cast<double>(sim.dem().particles().n_owned), n = 0.0;
  MPI_Allreduce(&n_local, &n, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  double split[4] = {0, 0, 0, 0}, split_max[4] = {0, 0, 0, 0};
  if (const auto* drv = sim.gas_driver()) {
    const auto& c = drv->cost();
    split[0] = c.dem - before.dem;
    split[1] = c.mapping - before.mapping;
    split[2] = c.gas - before.gas;
    split[3] = c.interpolation - before.interpolation;
  }
  MPI_Reduce(split, split_max, 4, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
  if (rank == 0) {
    const double ps = n * static_cast<double>(sim.dem().steps() - steps0) / wall;
    std::printf("particle-steps/s %.4e on %d %s (%.0f particles, %ld advances, %.3f s)\n", ps, ranks,
                distributed ? "ranks (distributed)" : "process (serial)", n, advances, wall);
    std::printf("split (max over ranks) dem %.3f s, mapping %.3f s, gas %.3f s, interpolation %.3f s\n", split_max[0],
                split_max[1], split_max[2], split_max[3]);
  }
  if (distributed && dist.gas) print_cells(dist, s0, s1, ranks, rank);
  MPI_Finalize();
  return 0;
}
