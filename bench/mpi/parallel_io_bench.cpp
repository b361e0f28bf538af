// Collective HDF5 output of a decomposed granular gas (solver/parallel/parallel_io.hpp):
// wall time of write_snapshot and write_checkpoint (the slowest rank, best and median of
// --reps), and of read_checkpoint, for a scene of n_side^3 particles; at one rank also the
// serial io::write_snapshot of the same state, for comparison.
//   mpiexec -n 2 build/bench/programs/bench_parallel_io [--nside 46] [--reps 5] [--dir DIR]
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "solver/dem/granular_gas.hpp"
#include "solver/dem/system.hpp"
#include "solver/io/checkpoint.hpp"
#include "solver/io/snapshot.hpp"
#include "solver/parallel/decomposition.hpp"
#include "solver/parallel/mpi_halo.hpp"
#include "solver/parallel/parallel_io.hpp"

namespace {

namespace fs = std::filesystem;
using namespace cgcm;

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// The slowest rank's time of f, best and median over reps.
template <class F>
std::pair<double, double> time_of(int reps, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    MPI_Barrier(MPI_COMM_WORLD);
    const double t0 = now();
    f();
    double mine = now() - t0, slowest = 0.0;
    MPI_Allreduce(&mine, &slowest, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    t.push_back(slowest);
  }
  std::sort(t.begin(), t.end());
  if (t.empty()) return {0.0, 0.0};
  return {t[0], t[t.size() / 2]};
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  std::size_t n_side = 46;
  int reps = 5;
  fs::path dir = fs::temp_directory_path() / "cgcm_bench_parallel_io";
  for (int a = 1; a + 1 < argc; a += 2) {
    if (!std::strcmp(argv[a], "--nside")) n_side = std::strtoul(argv[a + 1], nullptr, 10);
    else if (!std::strcmp(argv[a], "--reps")) reps = std::max(1, std::atoi(argv[a + 1]));
    else if (!std::strcmp(argv[a], "--dir")) dir = argv[a + 1];
  }
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (rank == 0) fs::create_directories(dir);
  MPI_Barrier(MPI_COMM_WORLD);

  dem::SystemConfig config;
  dem::Particles all = dem::granular_gas(n_side, 1e-4, 0.3, 2500.0, 2.0, 3, config.box);
  config.materials[0].density = 2500.0;
  config.max_impact_speed = 6.0;
  auto dec = std::make_shared<const parallel::Decomposition>(MPI_COMM_WORLD, config.box.length);
  auto halo = std::make_shared<parallel::MpiHalo>(dec, config.box);
  parallel::keep_owned(all, *dec, config.box);
  dem::System system(config, std::move(all), halo);
  std::vector<dem::PairForce> pairs;
  system.run(20);
  system.step_and_record(pairs);
  const io::RunInfo run{"bench-parallel-io", "[scene]\n", "0", ""};
  const io::Snapshot local = io::make_snapshot(system, pairs, run);
  const io::CheckpointData data = io::checkpoint_data(system, run);
  unsigned long n = local.n_particles(), total = 0, m = local.contacts.size(), contacts = 0;
  MPI_Allreduce(&n, &total, 1, MPI_UNSIGNED_LONG, MPI_SUM, MPI_COMM_WORLD);
  MPI_Allreduce(&m, &contacts, 1, MPI_UNSIGNED_LONG, MPI_SUM, MPI_COMM_WORLD);

  const io::WriteOptions options{true, true};
  const fs::path snap = dir / "snapshot.h5", ck = dir / "checkpoint.h5";
  const auto [s_best, s_med] = time_of(reps, [&] { parallel::write_snapshot(*dec, snap, local, nullptr, options); });
  const auto [c_best, c_med] = time_of(reps, [&] { parallel::write_checkpoint(*dec, ck, data, options); });
  const auto [r_best, r_med] = time_of(reps, [&] { (void)parallel::read_checkpoint(*dec, ck); });
  if (rank == 0) {
    std::printf("ranks %d, particles %lu, contacts %lu, snapshot %.1f MB, checkpoint %.1f MB\n", size, total, contacts,
                static_cast<double>(fs::file_size(snap)) / 1e6, static_cast<double>(fs::file_size(ck)) / 1e6);
    std::printf("parallel::write_snapshot    best %.3f s  median %.3f s\n", s_best, s_med);
    std::printf("parallel::write_checkpoint  best %.3f s  median %.3f s\n", c_best, c_med);
    std::printf("parallel::read_checkpoint   best %.3f s  median %.3f s\n", r_best, r_med);
  }
  if (size == 1) {  // the serial writer of the same state
    const auto [b, md] = time_of(reps, [&] { io::write_snapshot(dir / "serial.h5", local, options); });
    std::printf("io::write_snapshot (serial) best %.3f s  median %.3f s\n", b, md);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (rank == 0) fs::remove_all(dir);
  MPI_Finalize();
  return 0;
}
