// A scene's Simulation stepped for a fixed number of advances (coupling intervals, or DEM
// steps without gas) through the interface `cgcm run` uses, serially or over the
// decomposition (parallel::distribute) under mpiexec; bench/mpi_scaling.sh drives it.
//   [mpiexec -n N] coupled_scene SCENE.toml ADVANCES [warm-up ADVANCES=2] [--set KEY=VALUE ...]
// Serial (no mpiexec, N = 1) uses simulation::Simulation itself (FFT-PCG pressure, no halo);
// under mpiexec every N >= 1 runs distributed (hypre, MpiHalo). Prints the timed loop's
// particle-steps/s and the CfdDemStep cost split (max over ranks), one line each.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "solver/parallel/distributed_simulation.hpp"
#include "solver/scene/scene_reader.hpp"
#include "solver/simulation/simulation.hpp"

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
  for (int a = 3; a < argc; ++a) {
    const std::string s = argv[a];
    if (s == "--set" && a + 1 < argc) sets.emplace_back(argv[++a]);
    else warmup = std::atol(argv[a]);
  }
  const bool distributed = std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr;
  const cgcm::scene::Scene scene = cgcm::scene::read_scene(argv[1], sets);
  std::unique_ptr<cgcm::simulation::Simulation> serial;
  cgcm::parallel::DistributedSimulation dist;
  if (distributed) dist = cgcm::parallel::distribute(scene, MPI_COMM_WORLD);
  else serial = std::make_unique<cgcm::simulation::Simulation>(scene);
  cgcm::simulation::Simulation& sim = distributed ? *dist.simulation : *serial;
  for (long k = 0; k < warmup; ++k) sim.advance();
  const cgcm::coupling::CouplingCost before = sim.gas_driver() ? sim.gas_driver()->cost() : cgcm::coupling::CouplingCost{};
  const std::uint64_t steps0 = sim.dem().steps();
  MPI_Barrier(MPI_COMM_WORLD);
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < advances; ++k) sim.advance();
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
  MPI_Finalize();
  return 0;
}
