#pragma once
// A scene's Simulation over a domain decomposition (issue 15): the Decomposition of the box
// (cut planes on the gas cell faces when the scene has a gas), the DEM on this process's
// particles with an MpiHalo, and the gas and coupling on its block of cells with a
// GasDistribution. Every process calls distribute() with the same scene; every call on the
// result is collective.
#include <array>
#include <filesystem>
#include <memory>
#include <optional>

#include <mpi.h>

#include "solver/gas/gas_solver.hpp"
#include "solver/io/run_info.hpp"
#include "solver/io/snapshot.hpp"
#include "solver/parallel/decomposition.hpp"
#include "solver/parallel/gas_distribution.hpp"
#include "solver/parallel/mpi_halo.hpp"
#include "solver/scene/scene.hpp"
#include "solver/simulation/simulation.hpp"

namespace cgcm::parallel {

struct DistributedSimulation {
  std::shared_ptr<const Decomposition> decomposition;
  std::shared_ptr<MpiHalo> halo;
  std::shared_ptr<const GasDistribution> gas;  // null for a scene without gas
  std::unique_ptr<simulation::Simulation> simulation;
};

// The scene's initial state, split over the processes of comm: grid {0, 0, 0} is chosen by
// choose_grid; planes: other cut planes than the even ones. The initial particles are built
// on rank 0 (simulation::build_system) and each process gets the ones it owns
// (initial_state.hpp): O(N) memory on rank 0 at start-up, O(N / P) on the others. std::invalid_argument (on every
// process) for a decomposition that cannot serve the scene (subdomains thinner than the
// ghost range, gas blocks thinner than the mapping's layers); SceneError for a bad scene.
[[nodiscard]] DistributedSimulation distribute(const scene::Scene& scene, MPI_Comm comm, std::array<int, 3> grid = {0, 0, 0},
                                               const Planes* planes = nullptr);

// The same from a given DEM state of this process (its owned particles, e.g. read from a
// checkpoint by parallel::read_checkpoint and turned into a System by restore_system) and
// this process's block of a saved gas state (nullopt: a fresh gas mapped from the particles).
[[nodiscard]] DistributedSimulation distribute(const scene::Scene& scene, std::shared_ptr<const Decomposition> dec,
                                               dem::Particles owned, std::optional<gas::GasState> gas_state);

// The same from a System this process restored over `halo` (parallel::restore_system of its
// part of a checkpoint) and its block of the saved gas state.
[[nodiscard]] DistributedSimulation assemble(const scene::Scene& scene, std::shared_ptr<const Decomposition> dec,
                                             std::shared_ptr<MpiHalo> halo, dem::System system,
                                             std::optional<gas::GasState> gas_state);

// The Decomposition a scene's run uses on comm (cut planes on its gas cell faces).
[[nodiscard]] std::shared_ptr<const Decomposition> decompose(const scene::Scene& scene, MPI_Comm comm,
                                                             std::array<int, 3> grid = {0, 0, 0},
                                                             const Planes* planes = nullptr);

// The checkpoint a decomposed run writes (with each snapshot, and at its end): every
// process's part (io::checkpoint_data of its System, its gas block) with its exact state
// (parallel::ProcessState: the ghosts' velocities, the halo's swap lists, the pressure
// solver's kept hierarchy), so that a resume on as many processes continues bit for bit
// (resume_exact). snapshot: written with a snapshot, before the run checks its balance.
void write_run_checkpoint(const DistributedSimulation& parts, const std::filesystem::path& file, const io::RunInfo& run,
                          const io::WriteOptions& options, bool snapshot = false);

// A run continued from `file` on comm bit for bit: when the file holds the exact state of as
// many processes as comm has (a run's checkpoint, write_run_checkpoint), the Decomposition
// is made with its grid and cut planes (a rebalanced run goes on on its moved planes), every
// process's System is restored without a rebuild (read_exact, System::restore with the halo),
// the gas state and the pressure solver's hierarchy put back; `snapshot` says the file was
// written with a snapshot (the writing run then checked its balance: the caller does the
// same). nullopt, nothing read, for a file without such a state (a serial run's, another
// process count, a checkpoint written without it): resume through read_checkpoint and
// restore_system then (agreeing to round-off). Collective; errors as parallel_io's.
struct ExactResume {
  DistributedSimulation parts;
  bool snapshot = false;
};
[[nodiscard]] std::optional<ExactResume> resume_exact(const scene::Scene& scene, MPI_Comm comm,
                                                      const std::filesystem::path& file);

// Moving the cut planes during a run (LAMMPS' `balance shift`): clusters and slugs gather the
// particles of a fluidized bed along gravity, and with even planes a few processes hold most
// of them (workstation runs: 1.74 x the mean at 4 ranks).
inline constexpr double kRebalanceThreshold = 1.3;  // particles per process over the mean (issue 15)
inline constexpr double kRebalanceMinGain = 1.05;   // move only when the largest load drops by this factor

struct Rebalance {
  bool moved = false;
  int axis = 2;
  double before = 1.0, after = 1.0;  // largest particle count per process over the mean
};

// When the particles per process exceed threshold x their mean, the planes along the axis
// with the most processes (z on ties) are moved to cut equal particle counts (on gas cell
// faces, every slab at least the ghost range thick; load_balance.hpp); if that lowers the
// largest load by min_gain, the run continues on the new planes from `checkpoint`, which must
// hold this very state (the one a run writes with each snapshot): every process reads its part
// (parallel::read_checkpoint, restore_system) and the Simulation is rebuilt in place
// (Simulation::replace), so the state continues to round-off. Collective over the processes.
Rebalance rebalance(const scene::Scene& scene, DistributedSimulation& parts, const std::filesystem::path& checkpoint,
                    double threshold = kRebalanceThreshold, double min_gain = kRebalanceMinGain);

}  // namespace cgcm::parallel
