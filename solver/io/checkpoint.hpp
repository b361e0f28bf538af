#pragma once
// Checkpoints for restart: the complete DEM state (dem::System::save_state), in storage
// order and bit for bit (layout in solver/io/README.md); system_state() turns one back into
// the state dem::System::restore continues from bit for bit (README, "Bit-exact restart").
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "solver/dem/system.hpp"
#include "solver/io/run_info.hpp"
#include "solver/io/snapshot.hpp"  // WriteOptions

namespace cgcm::io {

inline constexpr const char* checkpoint_format = "cgcm-checkpoint";
inline constexpr std::uint64_t checkpoint_format_version = 1;
// Root attribute (uint64) of a checkpoint written by the processes of a domain decomposition
// together (solver/parallel/parallel_io.hpp): how many. Such a file holds the serial layout
// with the serial per-process datasets left empty (ghosts, neighbour list, per-entry
// history), so it restarts through a rebuild (parallel::restore_system), or on as many
// processes from its /process_state group (parallel::read_exact), never through
// system_state(); read_checkpoint ignores that group.
inline constexpr const char* checkpoint_processes = "processes";

struct Checkpoint {
  RunInfo run;
  std::string cgcm_version;  // filled by read_checkpoint
  double time = 0.0, dt = 0.0, skin = 0.0;
  std::uint64_t step = 0, rebuilds = 0;
  cgcm::Vec3 box_length{};
  // owned entries [0, n_owned) in storage order with every per-entry array (x, v, omega,
  // force, torque, radius, mass, inv_mass, inv_inertia, id, material, external_force);
  // positions as stored (not re-wrapped). No ghost entries. particles.shear: the
  // Lees-Edwards image offset and speed (root attributes shear_offset, shear_velocity;
  // absent, i.e. zero, in unsheared runs).
  dem::Particles particles;
  // ghost images made at the last neighbour-list rebuild (entry n_owned + g)
  std::vector<std::uint32_t> ghost_owner;
  std::vector<cgcm::Vec3> ghost_shift;
  // neighbour list (CSR over owned entries; partners index owned + ghost entries)
  std::vector<std::uint32_t> nl_first, nl_partner;
  // tangential history, one value and one active flag per list entry (list order) ...
  std::vector<cgcm::Vec3> history_values;
  std::vector<std::uint8_t> history_active;
  // ... and the same active entries keyed by ids (id_a < id_b, displacement oriented from
  // a to b, as ContactHistory's store): enough to restore it after any rebuild.
  std::vector<std::uint32_t> history_id_a, history_id_b;
  std::vector<cgcm::Vec3> history_displacement;
  // the rebuild trigger: System's bound on any displacement since the last rebuild [m]
  // (rebuild when > skin/2), System::displacement_bound(). Optional only so that files
  // written before it existed still read; system_state() requires it.
  std::optional<double> displacement_bound;
  // Written by this many processes of a domain decomposition (root attribute
  // checkpoint_processes); nullopt for a serial run's checkpoint.
  std::optional<std::uint64_t> processes;
  // Gas-coupled runs: the gas solver's state (gas::GasState flattened; io does not depend
  // on the gas library). Face fields store component d at [d * n_cells + c].
  struct Gas {
    std::uint64_t n_cells = 0;
    std::vector<double> u, eps_face, h_prev;  // 3 n_cells each
    std::vector<double> p, eps_cell;          // n_cells each
    double rho_bar = 0.0, dt_prev = 0.0, time = 0.0;
    std::uint64_t steps = 0;
  };
  std::optional<Gas> gas;
};

// The particles with their ghost entries re-created (add_ghost(owner, shift), the
// DEM's own formula): every entry, owned and ghost, equals the System's bit for bit at
// the time of the checkpoint (used by system_state()).
[[nodiscard]] dem::Particles particles_with_ghosts(const Checkpoint& checkpoint);

[[nodiscard]] Checkpoint make_checkpoint(const dem::System& system, RunInfo run);

// What write_checkpoint writes: views of the arrays, either a Checkpoint's own or a running
// System's (so that a run's checkpoint copies none of its state: at ~10^5 particles the copy
// was a sixth of the run's peak memory), and the scalars. The keyed histories are derived,
// so they are owned here.
struct CheckpointData {
  const RunInfo* run = nullptr;
  double time = 0.0, dt = 0.0, skin = 0.0;
  std::uint64_t step = 0, rebuilds = 0;
  cgcm::Vec3 box_length{};
  std::optional<double> displacement_bound;
  dem::ShearImages shear;
  std::size_t n_owned = 0;
  std::span<const cgcm::Vec3> x, v, omega, force, torque, external_force;
  std::span<const double> radius, mass, inv_mass, inv_inertia;
  std::span<const std::uint32_t> id, material;
  std::span<const std::uint32_t> ghost_owner;
  std::span<const cgcm::Vec3> ghost_shift;
  std::span<const std::uint32_t> nl_first, nl_partner;
  std::span<const cgcm::Vec3> history_values;
  std::span<const std::uint8_t> history_active;
  std::vector<std::uint32_t> history_id_a, history_id_b;
  std::vector<cgcm::Vec3> history_displacement;
  const Checkpoint::Gas* gas = nullptr;
};
// The checkpoint of a running System (its arrays viewed, not copied) with the given gas state.
[[nodiscard]] CheckpointData checkpoint_data(const dem::System& system, const RunInfo& run,
                                             const Checkpoint::Gas* gas = nullptr);
void write_checkpoint(const std::filesystem::path& file, const CheckpointData& data, const WriteOptions& options = {});

// The DEM state of a checkpoint, for dem::System::restore (bit-exact restart). Throws
// IoError when the checkpoint lacks the displacement bound (older files) or was written by
// the processes of a domain decomposition (processes: no neighbour list or ghosts to restore).
[[nodiscard]] dem::SystemState system_state(const Checkpoint& checkpoint);
// The clock, counters, rebuild trigger, dt and skin of a SystemState from a checkpoint
// (its displacement_bound must be present).
void set_state_scalars(dem::SystemState& state, const Checkpoint& checkpoint);
// ContactHistory's per-entry values (one per list entry) from the keyed histories, which
// are the active entries of the list in list order (checkpoint_data, and each process's rows
// of a decomposition's checkpoint): entry k of owned particle i gets the keyed displacement
// oriented from entry_id[i] to entry_id[partner[k]]. entry_id: the id of every entry, owned
// and ghost. IoError naming `file` when the keyed rows are not those active entries.
[[nodiscard]] std::vector<cgcm::Vec3> history_values_from_keyed(
    const std::filesystem::path& file, std::span<const std::uint32_t> first, std::span<const std::uint32_t> partner,
    std::span<const std::uint32_t> entry_id, std::span<const std::uint8_t> active, std::span<const std::uint32_t> id_a,
    std::span<const std::uint32_t> id_b, std::span<const cgcm::Vec3> displacement);

// DIR/checkpoint.h5 (one per run, replaced atomically: the previous one stays valid
// until the new one is complete).
[[nodiscard]] std::filesystem::path checkpoint_path(const std::filesystem::path& dir);

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& checkpoint, const WriteOptions& options = {});
// Throws IoError (file + dataset) for missing/foreign/truncated files, wrong shapes or an
// inconsistent neighbour list or history.
[[nodiscard]] Checkpoint read_checkpoint(const std::filesystem::path& file);

}  // namespace cgcm::io
