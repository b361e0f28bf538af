#pragma once
// HDF5 snapshots and checkpoints of a domain decomposition (issue 15): one file per
// snapshot or checkpoint, written by every process of a Decomposition together (parallel
// HDF5 over MPI-IO, collective transfers), in the layout of the serial files
// (solver/io/README.md), so io::read_snapshot, io::read_checkpoint, cgcm-analyze and h5py
// read them unchanged.
//
// Snapshots: the file holds exactly what io::write_snapshot writes for the union of the
// processes' parts: particles sorted by id over all processes (each process sends its
// particles to the process that holds their id range, which sorts them and writes one
// contiguous block of rows), the contacts in rank order (each pair is recorded once, by the
// process that lists it), the gas fields as the blocks of the whole (nz, ny, nx[, 3])
// arrays. tests/parallel/parallel_io_test.cpp compares every dataset and attribute with the
// serial writer's file, byte for byte.
//
// Checkpoints: particles sorted by id (so the file does not depend on the number of
// processes), the keyed contact histories (id_a < id_b) in rank order, the gas state as
// blocks of the whole (3, n_cells) and (n_cells) arrays, the root attribute
// io::checkpoint_processes and the Decomposition's grid and cut planes (root attributes
// grid, planes_x, planes_y, planes_z). The serial datasets of the ghosts, neighbour list and
// per-entry histories belong to one process's storage order and are left empty: a checkpoint
// of N processes resumes on any M (read_checkpoint: each process takes what lies in its
// subdomain) through a rebuild (restore_system), which agrees with the uninterrupted run to
// round-off (the next step's first half-kick uses the saved forces and torques, the
// histories are exact, only the summation order after the restart differs).
//
// Given each process's ProcessState, a checkpoint also holds the group /process_state: every
// process's exact state in rank order (the storage order of its owned particles as rows of
// /particles, its ghosts' velocities and spins, neighbour list, history flags, MpiHalo swap
// lists and pressure solver state; the rest follows from what the file holds, bit for bit).
// read_exact gives a process of the same grid and planes its state back, and a resume on as
// many processes continues bit for bit (solver/io/README.md has the layout).
//
// Every function here is collective over dec.comm(). A failure on any process (a missing or
// foreign file, inconsistent input, an HDF5 error) throws on every process, with the message
// of the lowest-ranked one that failed (an io::IoError naming the file, or the
// std::invalid_argument of the check), never a deadlock. Writes are atomic as the serial
// ones: NAME.tmp is written together, and renamed onto NAME by rank 0 once every process has
// closed it; another run's file is refused unless options.overwrite_foreign.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "solver/dem/system.hpp"
#include "solver/io/cell_fields.hpp"
#include "solver/io/checkpoint.hpp"
#include "solver/io/snapshot.hpp"
#include "solver/parallel/decomposition.hpp"
#include "solver/parallel/mpi_halo.hpp"

namespace cgcm::parallel {

// This process's gas cells for a snapshot: `grid` is the whole grid (its cells those of the
// Decomposition), each field's values cover this process's block (LocalBlock::of(dec):
// Decomposition::cell_range per axis), x-fastest over the block, vector components
// interleaved, as io::FieldView over a whole grid. Every process gives the same fields.
struct LocalFields {
  io::CellGrid grid;
  std::vector<io::FieldView> fields;
};

// One snapshot file from every process's part. `local`: io::make_snapshot(system, pairs,
// run) of this process's System (its owned particles, sorted by id, and the pairs it
// recorded; partners that are ghosts of another process are named by id); its run, time,
// dt, step and box must be every process's. gas: this process's block, on every process or on
// none. A sheared run's snapshot (local.shear: this process's io::make_shear_record, on every
// process, with the same rate and offset) gets the serial /shear group, the record of the
// whole box: the stress sums added over the processes, T and the layer means of eq. (2.16)
// over every process's particles (shear_record below).
void write_snapshot(const Decomposition& dec, const std::filesystem::path& file, const io::Snapshot& local,
                    const LocalFields* gas = nullptr, const io::WriteOptions& options = {});

// The Lees-Edwards record of the whole box (io::make_shear_record of the serial run) from every
// process's System and recorded pairs (each pair recorded once, by the process listing it):
// what a snapshot's /shear group and summary.json's "shear" series hold. It agrees with the
// serial record to the order of the sums. Collective over comm.
[[nodiscard]] io::ShearRecord shear_record(MPI_Comm comm, const dem::System& system,
                                           std::span<const dem::PairForce> pairs);

// What a checkpoint adds for a bit-exact resume on the same processes (the /process_state
// group), beside io::checkpoint_data of the same System: views of its ghost entries'
// velocities and spins (a step ends with them half a kick behind their owners', so they
// follow from nothing else), its halo's swap lists, and the pressure solver's kept state
// (GasDistribution::pressure_state; empty without gas). snapshot: written with a snapshot,
// right before a run checks its balance (a resume from it makes the same check).
struct ProcessState {
  std::span<const Vec3> ghost_v, ghost_omega;
  HaloSwaps swaps;
  std::vector<double> pressure;
  bool snapshot = false;
};
// This process's ProcessState of `system` over `halo` (the ghost arrays viewed, not copied).
[[nodiscard]] ProcessState process_state(const dem::System& system, const MpiHalo& halo);

// One checkpoint file from every process's part: io::checkpoint_data(system, run, gas) of
// this process's System, with gas (when given) this process's block of gas::GasState
// flattened as simulation::gas_checkpoint does (n_cells = the block's cells, face component
// d at d * n_cells + c, c x-fastest over the block). Scalars (time, dt, skin, step, rebuilds,
// displacement bound, the gas's rho_bar, dt_prev, time and steps, the Lees-Edwards offset and
// speed) must be every process's; a sheared run's file carries the serial root attributes
// shear_offset and shear_velocity. exact (on every process or on none): this process's
// ProcessState of the System `local` views, written to /process_state; std::invalid_argument
// on every process when it does not fit `local`.
void write_checkpoint(const Decomposition& dec, const std::filesystem::path& file, const io::CheckpointData& local,
                      const io::WriteOptions& options = {}, const ProcessState* exact = nullptr);

// What a checkpoint says about the processes that wrote it, read by every process of comm:
// processes (nullopt: a serial run's file), the grid and cut planes of their Decomposition
// (empty planes for a file without them), whether it holds every process's exact state
// (/process_state), and whether that was written with a snapshot. IoError on every process
// for a missing, foreign or damaged file.
struct CheckpointLayout {
  std::optional<std::uint64_t> processes;
  std::array<int, 3> grid{0, 0, 0};
  Planes planes;
  bool exact = false, snapshot = false;
};
[[nodiscard]] CheckpointLayout read_checkpoint_layout(MPI_Comm comm, const std::filesystem::path& file);

// This process's exact part of a checkpoint written by the processes of a Decomposition with
// dec's grid and planes (CheckpointLayout::exact): the root attributes and this process's
// gas block in `checkpoint` (its particles and histories left empty), the System's state as
// it was saved, owned and ghost entries in storage order with every field, neighbour list,
// per-entry histories and counters (the ghosts made through `halo`, whose swaps are restored:
// MpiHalo::restore), which dem::System::restore(config, state, halo) continues bit for bit,
// and the pressure solver's state (GasDistribution::restore_pressure_state). IoError on every
// process when the file holds no exact part of these processes (another count, grid or
// planes), or when it does not fit the file's particles and histories.
struct ExactPart {
  io::Checkpoint checkpoint;
  dem::SystemState state;
  std::vector<double> pressure;
  bool snapshot = false;
};
[[nodiscard]] ExactPart read_exact(const Decomposition& dec, const std::filesystem::path& file, MpiHalo& halo);

// This process's part of a checkpoint written by any number of processes, or by a serial
// run: the particles whose position (wrapped into the box) lies in its subdomain, sorted by
// id, as stored (positions not re-wrapped, every field bit for bit); the keyed histories of
// the pairs with a particle here (the processes that may list the pair), sorted by
// (id_a, id_b); the gas block of this process (n_cells = the block's cells, as written above;
// simulation::gas_state turns it into a gas::GasState), which needs a Decomposition on the
// checkpoint's gas grid; particles.shear: the Lees-Edwards offset and speed of a sheared run
// (a Decomposition that leaves x uncut, so the owner follows from y and z, which the sliding
// wrap leaves as the plain one does). Ghosts, neighbour list and per-entry history stay empty; processes
// is the writer's count (nullopt: a serial run's file). IoError on every process for a
// missing, foreign or damaged file, a history naming a particle the file lacks, or a gas grid
// that is not the Decomposition's. gas = false leaves a saved gas state unread (a start of
// another scene from this state, on its own gas grid or none).
[[nodiscard]] io::Checkpoint read_checkpoint(const Decomposition& dec, const std::filesystem::path& file,
                                             bool gas = true);

// The System of this process continuing a checkpoint on the same scene (config: the run's),
// over `halo`: built from the owned particles of read_checkpoint (the constructor rebuilds:
// ghosts, neighbour list), the keyed histories seeded, then the saved force and torque of
// every particle put back (the next step's first half-kick is the writing run's), and the
// clock set to the checkpoint's time and step. std::invalid_argument when config gives
// another dt or skin than the checkpoint's (another scene).
[[nodiscard]] dem::System restore_system(dem::SystemConfig config, const io::Checkpoint& local,
                                         std::shared_ptr<MpiHalo> halo);

// The failure rule above for any step: runs `step` on every process of comm; if it threw on
// any, every process throws the lowest failing rank's exception (io::IoError and
// std::invalid_argument keep their type, anything else is a std::runtime_error with its
// message). `step` must make no collective call after a point where it may throw.
void all_or_none(MPI_Comm comm, const std::function<void()>& step);

}  // namespace cgcm::parallel
