#pragma once
// Whether this process is one of several started by an MPI launcher (mpirun/mpiexec of Open
// MPI or MPICH, Slurm's srun), read from the environment the launcher sets, without
// initialising MPI: `cgcm run` initialises MPI (MpiSession) only when it runs split over
// several processes (app/distributed_run.hpp), so a serial run needs no MPI runtime.
#include <mpi.h>

#include <algorithm>
#include <cstdlib>
#include <string>

namespace cgcm::app {

struct Launch {
  int processes = 1;
  int rank = 0;
};

[[nodiscard]] inline Launch mpi_launch() {
  const auto read = [](const char* name) -> int {
    const char* v = std::getenv(name);
    return v ? std::atoi(v) : -1;
  };
  const char* const sizes[] = {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_STEP_NUM_TASKS"};
  const char* const ranks[] = {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "SLURM_PROCID"};
  for (int k = 0; k < 3; ++k)
    if (const int n = read(sizes[k]); n > 0) return {n, std::max(0, read(ranks[k]))};
  return {};
}

// MPI_Init / MPI_Finalize around a run over several processes.
class MpiSession {
 public:
  MpiSession() { MPI_Init(nullptr, nullptr); }
  ~MpiSession() { MPI_Finalize(); }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

}  // namespace cgcm::app
