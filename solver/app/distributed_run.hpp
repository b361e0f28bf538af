#pragma once
// `cgcm run` started as several processes (mpirun / srun, issue 15): the scene split over
// them (parallel::distribute: one block of the box and of the gas grid per process), the same
// step loop and summary as a serial run, and the outputs written by every process together:
// HDF5 snapshots and checkpoints, one file each in the serial layout (parallel_io.hpp), and
// the VTK series as one piece per process under .pvtp/.pvti summaries, so the analysis,
// ParaView, --resume (on any number of processes) and a serial run read them. Every scene
// runs so: gas-coupled, Lees-Edwards shear (x left uncut), --start-from another run's state.
//   A divergence (the DEM's, every process stopping at the same step, or the gas CFL) ends the
//   run as in serial: status "diverged", summary.json written, the last checkpoint kept. Any
//   other failure inside a step (on one process, while the others may wait in a collective
//   call) aborts every process (MPI_Abort, exit 4) after the failing process wrote summary.json:
//   status "failed", its message and the last checkpoint, without the final budgets.
#include <mpi.h>

#include <nlohmann/json.hpp>

#include "solver/app/run_driver.hpp"
#include "solver/scene/scene.hpp"

namespace cgcm::app {

// Collective over comm (MPI initialised by the caller). The summary on every process (rank 0
// writes summary.json); a bad start throws the same std::runtime_error / SceneError on every
// process before anything is written.
nlohmann::json run_scene_distributed(const scene::Scene& scene, const RunOptions& options, MPI_Comm comm);

}  // namespace cgcm::app
