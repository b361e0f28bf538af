#pragma once
// What the tests of tests/parallel need from MPI to compare a decomposed state with the
// serial one: this process's rank, the process count, every process's values on every
// process, the largest value over the processes, rank 0's string everywhere, a directory
// every process sees, and a communicator of the first n processes.
#include <mpi.h>
#include <unistd.h>

#include <cstddef>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace cgcm::parallel::test {

inline int world_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

inline int world_size() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

// Every process's values, concatenated in rank order, on every process of comm.
inline std::vector<double> allgather(const std::vector<double>& mine, MPI_Comm comm = MPI_COMM_WORLD) {
  int n = 1;
  MPI_Comm_size(comm, &n);
  int count = static_cast<int>(mine.size());
  std::vector<int> counts(static_cast<std::size_t>(n)), offsets(static_cast<std::size_t>(n), 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (std::size_t r = 1; r < counts.size(); ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<double> all(static_cast<std::size_t>(offsets.back() + counts.back()));
  MPI_Allgatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, comm);
  return all;
}

inline double max_over_ranks(double v) {
  double m = 0.0;
  MPI_Allreduce(&v, &m, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return m;
}

// Rank 0's string on every process of MPI_COMM_WORLD.
inline std::string broadcast(std::string s) {
  unsigned long n = s.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG, 0, MPI_COMM_WORLD);
  s.resize(n);
  MPI_Bcast(s.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
  return s;
}

// A directory every rank sees, made by rank 0, removed at the end of the test.
struct SharedDir {
  std::filesystem::path path;
  explicit SharedDir(const std::string& name) {
    namespace fs = std::filesystem;
    std::string p;
    if (world_rank() == 0) {
      p = (fs::temp_directory_path() / ("cgcm_test_" + name + "_" + std::to_string(::getpid()))).string();
      fs::remove_all(p);
      fs::create_directories(p);
    }
    path = broadcast(p);
  }
  ~SharedDir() {
    MPI_Barrier(MPI_COMM_WORLD);
    std::error_code ec;
    if (world_rank() == 0) std::filesystem::remove_all(path, ec);
  }
  SharedDir(const SharedDir&) = delete;
  SharedDir& operator=(const SharedDir&) = delete;
};

// The first n ranks of the world (MPI_COMM_NULL on the others).
struct FirstRanks {
  MPI_Comm comm = MPI_COMM_NULL;
  explicit FirstRanks(int n) { MPI_Comm_split(MPI_COMM_WORLD, world_rank() < n ? 0 : MPI_UNDEFINED, 0, &comm); }
  ~FirstRanks() {
    if (comm != MPI_COMM_NULL) MPI_Comm_free(&comm);
  }
  FirstRanks(const FirstRanks&) = delete;
  FirstRanks& operator=(const FirstRanks&) = delete;
  [[nodiscard]] bool in() const noexcept { return comm != MPI_COMM_NULL; }
};

}  // namespace cgcm::parallel::test
