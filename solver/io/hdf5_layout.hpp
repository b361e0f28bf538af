#pragma once
// The groups, datasets and attributes of the snapshot and checkpoint formats (layout in
// solver/io/README.md), written in the format's order. One list for both writers of each
// format: the serial ones (snapshot.cpp, checkpoint.cpp: one process, every row) and the
// collective ones of a decomposed run (solver/parallel/parallel_io.cpp: every process calls
// each function with the same whole shapes and attributes, and its own rows or cells).
// Rows: which rows of the particle, contact and history arrays the caller's values are;
// CellPart: which cells of the gas grid. The readers of checkpoints take rows and cells too
// (each process of a restart reads a share of the rows, then the rows travel to their owners).
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "solver/io/cell_fields.hpp"
#include "solver/io/checkpoint.hpp"
#include "solver/io/hdf5_handles.hpp"
#include "solver/io/snapshot.hpp"

namespace cgcm::io::layout {

using h5::Rows;

// The cells [lo, lo + n) (per axis x, y, z) of a grid of `cells` that the caller's values
// cover, x-fastest over the block (the layout of parallel::LocalBlock); all of them serially.
struct CellPart {
  std::array<std::size_t, 3> cells{1, 1, 1}, lo{0, 0, 0}, n{1, 1, 1};
  [[nodiscard]] static CellPart all(const std::array<std::size_t, 3>& cells) noexcept { return {cells, {0, 0, 0}, cells}; }
  [[nodiscard]] std::size_t block_cells() const noexcept { return n[0] * n[1] * n[2]; }
  [[nodiscard]] bool whole() const noexcept { return lo == std::array<std::size_t, 3>{0, 0, 0} && n == cells; }
  // The block of a (nz, ny, nx[, 3]) field of the snapshot's /gas group.
  [[nodiscard]] h5::Part field(int components) const;
  // The block of a (rows, n_cells) array over the flat x-fastest cell index, every row (the
  // checkpoint's gas: one row per face component, or one row).
  [[nodiscard]] h5::Part flat(std::size_t rows) const;
};

// ---- snapshots (the serial write_snapshot's checks come first)
// Root attributes: identity, time, dt, step, box_length.
void write_snapshot_root(const h5::Node& root, const Snapshot& s);
// /particles: s holds rows.count particles, sorted by id, rows [first, + count) of total.
void write_snapshot_particles(const h5::Node& root, const Snapshot& s, const Rows& rows);
// /contacts: c holds rows.count of rows.total pairs.
void write_contacts(const h5::Node& root, const ContactList& c, const Rows& rows);
// /shear: the Lees-Edwards record of the whole box (attributes only, every process the same).
void write_shear(const h5::Node& root, const ShearRecord& r);
// /gas: attributes of `grid` (grid.n = cells.cells), then each field over the cells of `cells`.
void write_gas_fields(const h5::Node& root, const CellGrid& grid, std::span<const FieldView> fields,
                      const CellPart& cells);

// ---- checkpoints
// The rows of each array of a checkpoint's pair state that the caller holds.
struct PairStateRows {
  Rows ghosts;    // /ghosts/owner, shift
  Rows first;     // /neighbour_list/first (n + 1 rows)
  Rows partner;   // /neighbour_list/partner
  Rows history;   // /contact_history/active (as partner, or none without friction)
  Rows keyed;     // /contact_history/id_a, id_b, displacement
  [[nodiscard]] static PairStateRows all(const CheckpointData& c) noexcept;
};
// Root attributes (identity, time, dt, skin, step, rebuilds, displacement_bound, shear,
// box_length, then `processes` where given: a checkpoint of a decomposed run).
void write_checkpoint_root(const h5::Node& root, const CheckpointData& c, const std::uint64_t* processes = nullptr);
// /particles: c holds rows.count of rows.total particles.
void write_checkpoint_particles(const h5::Node& root, const CheckpointData& c, const Rows& rows);
void write_pair_state(const h5::Node& root, const CheckpointData& c, const PairStateRows& rows);
// /gas: gs holds the cells of `cells` (face component d at d * block + c, block = its cell
// count); the attribute n_cells is the whole grid's.
void write_checkpoint_gas(const h5::Node& root, const Checkpoint::Gas& gs, const CellPart& cells);

// The number of particles and keyed histories of a checkpoint (the extents of
// /particles/id and /contact_history/id_a), the rows a reader shares out.
[[nodiscard]] std::uint64_t checkpoint_particle_count(const h5::Node& root);
[[nodiscard]] std::uint64_t checkpoint_keyed_count(const h5::Node& root);
// The checkpoint-only root attributes (read_header has the common ones).
void read_checkpoint_root(const h5::Node& root, Checkpoint& c);
// Rows of /particles into p (p.n_owned = rows.count, no ghosts).
void read_checkpoint_particles(const h5::Node& root, dem::Particles& p, const Rows& rows);
// Rows of the keyed histories.
void read_keyed_history(const h5::Node& root, Checkpoint& c, const Rows& rows);
// /gas: all of it (cells null), or the cells of `cells`, whose whole grid must have the
// file's n_cells; n_cells is then the block's count (as a process's state holds it).
[[nodiscard]] Checkpoint::Gas read_checkpoint_gas(const h5::Node& root, const CellPart* cells);

// The writers' preconditions on what one process holds (std::invalid_argument naming the
// array): equal lengths; a snapshot's ids unique and ascending (make_snapshot sorts them).
void check(const Snapshot& s);
void check(const CheckpointData& c);

}  // namespace cgcm::io::layout
