#pragma once
// Ghost layers around a process's block of gas cells (Decomposition::cell_range) and the two
// halo operations of particle-mesh coupling (AMReX's FillBoundary and SumBoundary):
//   sum_into_owners  particles deposit into the block and its ghost layers; each ghost
//                    layer's values are then added to the cells they stand for on the
//                    neighbour (reverse), and the ghost layers zeroed;
//   fill_ghosts      each ghost layer gets the values of the cells it stands for (forward),
//                    for interpolation and stencils that reach past the block.
// Axis by axis (x, y, z), each exchange spanning the padded extent of the other axes, so
// the edge and corner layers travel in two or three hops. A process that is its own
// neighbour along an axis (one process there) wraps its own layers: the serial periodic fold.
// Fields are stored x-fastest over the padded block, `components` values per cell interleaved.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "solver/parallel/decomposition.hpp"

namespace cgcm::parallel {

// What one process's halo operations did since the last reset (the inputs of the coupled
// scaling model, bench/mpi/coupled_model.py). A message is one MPI_Sendrecv's send: one per
// (cut axis, direction) with ghost layers that way, whether or not both neighbours along the
// axis are the same process; an uncut axis (one process along it) wraps the layers in place
// and counts as a local wrap, no message.
struct CellHaloTraffic {
  std::uint64_t fills = 0, sums = 0;        // fill_ghosts / sum_into_owners calls
  std::uint64_t messages = 0, bytes = 0;    // sent to another process (payload bytes)
  std::uint64_t local_wraps = 0, local_bytes = 0;  // slabs wrapped in place on an uncut axis
  CellHaloTraffic& operator+=(const CellHaloTraffic& b) noexcept {
    fills += b.fills;
    sums += b.sums;
    messages += b.messages;
    bytes += b.bytes;
    local_wraps += b.local_wraps;
    local_bytes += b.local_bytes;
    return *this;
  }
};

class CellHalo {
 public:
  // ghost_lo / ghost_hi: layers below / above the block along each axis (e.g. 1 / 2 for the
  // TSC kernel on the face lattice). Throws std::invalid_argument when the decomposition has
  // no gas grid, or a block is thinner than a ghost layer count (one hop per face).
  // traffic: where the counts go (several halos may share one); null: a counter of its own.
  CellHalo(const Decomposition& dec, std::array<int, 3> ghost_lo, std::array<int, 3> ghost_hi,
           std::shared_ptr<CellHaloTraffic> traffic = nullptr);

  // The block's cells along each axis, and its padded extent.
  [[nodiscard]] const std::array<int, 3>& cells() const noexcept { return n_; }
  [[nodiscard]] const std::array<int, 3>& padded() const noexcept { return pad_; }
  // The global index of local cell 0 along each axis.
  [[nodiscard]] const std::array<int, 3>& first_cell() const noexcept { return lo_; }
  [[nodiscard]] std::size_t size() const noexcept {
    return static_cast<std::size_t>(pad_[0]) * static_cast<std::size_t>(pad_[1]) * static_cast<std::size_t>(pad_[2]);
  }
  // Padded index of local cell (i, j, k), i in [-ghost_lo, n + ghost_hi).
  [[nodiscard]] std::size_t index(int i, int j, int k) const noexcept {
    return static_cast<std::size_t>(i + glo_[0]) +
           static_cast<std::size_t>(pad_[0]) *
               (static_cast<std::size_t>(j + glo_[1]) + static_cast<std::size_t>(pad_[1]) * static_cast<std::size_t>(k + glo_[2]));
  }

  void sum_into_owners(std::span<double> field, int components = 1);
  void fill_ghosts(std::span<double> field, int components = 1);

  [[nodiscard]] const CellHaloTraffic& traffic() const noexcept { return *traffic_; }
  void reset_traffic() noexcept { *traffic_ = CellHaloTraffic{}; }

 private:
  // The padded cells of the slab of layers [first, first + count) along axis d (all of the
  // padded extent along the other two), appended to / read from a buffer in one fixed order.
  template <class F>
  void for_slab(int d, int first, int count, F&& f) const;
  // One slab along axis d: sent to `to` and received from `from`, or wrapped in place.
  void exchange(int d, std::vector<double>& out, int to, std::vector<double>& in, int from);

  const Decomposition* dec_;
  std::array<int, 3> n_{}, lo_{}, glo_{}, ghi_{}, pad_{};
  std::vector<double> out_, in_;
  std::shared_ptr<CellHaloTraffic> traffic_;
};

}  // namespace cgcm::parallel
