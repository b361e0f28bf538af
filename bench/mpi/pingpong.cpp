// Point-to-point latency and bandwidth between ranks 0 and 1, and the time of a one-double
// MPI_Allreduce over all ranks: the interconnect inputs of the DEM scaling model
// (bench/mpi/dem_model.py). Blocking MPI_Send/MPI_Recv ping-pong, half the round trip per
// size, the median of `reps` timed batches; prints one line `pingpong {json}`.
//   mpiexec -n 2 [...] build/bench/programs/bench_pingpong [reps]
// On one machine this measures shared memory, not a cluster interconnect.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <mpi.h>

namespace {
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  if (ranks < 2) {
    if (rank == 0) std::fprintf(stderr, "bench_pingpong: run with at least 2 ranks\n");
    MPI_Finalize();
    return 2;
  }
  const int reps = argc > 1 ? std::max(3, std::atoi(argv[1])) : 7;
  std::vector<char> buf(std::size_t{1} << 23);
  std::string sizes_json, times_json;
  for (std::size_t bytes = 8; bytes <= buf.size(); bytes *= 8) {
    const int iters = bytes <= 65536 ? 2000 : (bytes <= 1 << 20 ? 200 : 40);
    std::vector<double> half;
    for (int r = 0; r < reps; ++r) {
      MPI_Barrier(MPI_COMM_WORLD);
      const double t0 = now();
      for (int i = 0; i < iters; ++i) {
        if (rank == 0) {
          MPI_Send(buf.data(), static_cast<int>(bytes), MPI_CHAR, 1, 1, MPI_COMM_WORLD);
          MPI_Recv(buf.data(), static_cast<int>(bytes), MPI_CHAR, 1, 2, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        } else if (rank == 1) {
          MPI_Recv(buf.data(), static_cast<int>(bytes), MPI_CHAR, 0, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
          MPI_Send(buf.data(), static_cast<int>(bytes), MPI_CHAR, 0, 2, MPI_COMM_WORLD);
        }
      }
      half.push_back((now() - t0) / (2.0 * iters));
    }
    char item[64];
    std::snprintf(item, sizeof item, "%s%zu", sizes_json.empty() ? "" : ", ", bytes);
    sizes_json += item;
    std::snprintf(item, sizeof item, "%s%.4e", times_json.empty() ? "" : ", ", median(half));
    times_json += item;
  }
  // one-double allreduce over every rank (the DEM step's rebuild decision)
  std::vector<double> ar;
  for (int r = 0; r < reps; ++r) {
    double x = rank, y = 0.0;
    MPI_Barrier(MPI_COMM_WORLD);
    const double t0 = now();
    for (int i = 0; i < 2000; ++i) MPI_Allreduce(&x, &y, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    ar.push_back((now() - t0) / 2000.0);
  }
  const double allreduce = median(ar);
  if (rank == 0)
    std::printf("pingpong {\"ranks\": %d, \"bytes\": [%s], \"half_round_trip_s\": [%s], \"allreduce_s\": %.4e}\n", ranks,
                sizes_json.c_str(), times_json.c_str(), allreduce);
  MPI_Finalize();
  return 0;
}
