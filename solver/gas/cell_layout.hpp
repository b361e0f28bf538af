#pragma once
// Where the cell fields of a GasSolver and a TwoWayCoupling live (grid.hpp's MAC layout,
// one index c per cell shared by the scalars and the three face fields):
//   whole grid   one process holds the periodic grid: storage = the grid's cells, x fastest;
//                a cell's neighbours wrap periodically; every cell is owned.
//   block        one process of a decomposed grid (distribution.hpp) holds the cells
//                lo[d] .. lo[d] + n[d] - 1 of each axis, padded by one ghost layer on every
//                side, edges and corners included: storage (n_x + 2)(n_y + 2)(n_z + 2),
//                x fastest. A cell's neighbours are its storage neighbours (no wrap): a
//                stencil of an owned cell reads ghosts, which the Distribution fills from
//                the cells they stand for, and a flux written into a ghost is summed back
//                into its owner. One layer serves every stencil of the gas step: the
//                7-point operators and the edge (lower d, lower e) terms of the viscous and
//                convective fluxes.
// The whole-grid layout keeps the serial arithmetic as it was: for_owned visits 0 .. n - 1.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "solver/gas/grid.hpp"

namespace cgcm::gas {

class CellLayout {
 public:
  // The whole periodic grid.
  explicit CellLayout(const Grid& grid) : n_(grid.dims()), pad_(n_), block_(false) {
    nbr_.resize(6 * size());  // the grid's own periodic neighbours
    for (std::size_t c = 0; c < size(); ++c)
      for (int d = 0; d < 3; ++d) {
        nbr_[6 * c + 2 * static_cast<std::size_t>(d)] = static_cast<std::uint32_t>(grid.lower(c, d));
        nbr_[6 * c + 2 * static_cast<std::size_t>(d) + 1] = static_cast<std::uint32_t>(grid.upper(c, d));
      }
  }
  // The block of cells lo .. lo + n - 1 (inside the grid, n >= 1) with one ghost layer.
  CellLayout(const Grid& grid, std::array<int, 3> lo, std::array<int, 3> n) : lo_(lo), n_(n), block_(true) {
    for (std::size_t d = 0; d < 3; ++d) {
      if (n[d] < 1 || lo[d] < 0 || lo[d] + n[d] > grid.n(static_cast<int>(d)))
        throw std::invalid_argument("gas::CellLayout: the block does not lie inside the grid");
      pad_[d] = n[d] + 2;
    }
    build_block_neighbours();
  }

  [[nodiscard]] bool is_block() const noexcept { return block_; }
  // Storage size (ghosts included) and the number of owned cells.
  [[nodiscard]] std::size_t size() const noexcept { return count(pad_); }
  [[nodiscard]] std::size_t owned() const noexcept { return count(n_); }
  // Owned cells per axis, their first global cell, and the storage extent per axis.
  [[nodiscard]] const std::array<int, 3>& cells() const noexcept { return n_; }
  [[nodiscard]] const std::array<int, 3>& first_cell() const noexcept { return lo_; }
  [[nodiscard]] const std::array<int, 3>& padded() const noexcept { return pad_; }
  // Storage index of local cell (i, j, k); i in [0, n) is owned, -1 and n are ghosts (block).
  [[nodiscard]] std::size_t index(int i, int j, int k) const noexcept {
    const int g = block_ ? 1 : 0;
    return static_cast<std::size_t>(i + g) +
           static_cast<std::size_t>(pad_[0]) * (static_cast<std::size_t>(j + g) + static_cast<std::size_t>(pad_[1]) * static_cast<std::size_t>(k + g));
  }
  // The neighbour of storage cell c one step down (c - e_d) or up (c + e_d) along d; on the
  // outermost ghost layer of a block the missing neighbour is c itself (no owned stencil reads it).
  [[nodiscard]] std::size_t lower(std::size_t c, int d) const noexcept { return nbr_[6 * c + 2 * static_cast<std::size_t>(d)]; }
  [[nodiscard]] std::size_t upper(std::size_t c, int d) const noexcept { return nbr_[6 * c + 2 * static_cast<std::size_t>(d) + 1]; }

  // f(c) for every owned storage index c, x fastest.
  template <class F>
  void for_owned(F&& f) const {
    if (!block_) {
      const std::size_t n = size();
      for (std::size_t c = 0; c < n; ++c) f(c);
      return;
    }
    for (int k = 0; k < n_[2]; ++k)
      for (int j = 0; j < n_[1]; ++j) {
        const std::size_t row = index(0, j, k);
        for (int i = 0; i < n_[0]; ++i) f(row + static_cast<std::size_t>(i));
      }
  }
  // The owned values of a storage field, x fastest over the block (the whole grid: a copy),
  // and back (ghosts left as they are).
  [[nodiscard]] std::vector<double> pack(std::span<const double> storage) const {
    std::vector<double> out;
    out.reserve(owned());
    for_owned([&](std::size_t c) { out.push_back(storage[c]); });
    return out;
  }
  void unpack(std::span<const double> compact, std::span<double> storage) const {
    if (compact.size() != owned() || storage.size() != size()) throw std::invalid_argument("gas::CellLayout::unpack: size mismatch");
    std::size_t k = 0;
    for_owned([&](std::size_t c) { storage[c] = compact[k++]; });
  }

 private:
  static std::size_t count(const std::array<int, 3>& n) noexcept {
    return static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(n[2]);
  }
  void build_block_neighbours() {
    const std::size_t nc = size();
    if (nc > std::size_t{0xffffffffu}) throw std::invalid_argument("gas::CellLayout: too many cells");
    nbr_.resize(6 * nc);
    for (int k = 0; k < pad_[2]; ++k)
      for (int j = 0; j < pad_[1]; ++j)
        for (int i = 0; i < pad_[0]; ++i) {
          const std::array<int, 3> ijk{i, j, k};
          const std::size_t c = raw(ijk);
          for (std::size_t d = 0; d < 3; ++d) {
            std::array<int, 3> lo = ijk, hi = ijk;
            lo[d] = ijk[d] > 0 ? ijk[d] - 1 : ijk[d];
            hi[d] = ijk[d] + 1 < pad_[d] ? ijk[d] + 1 : ijk[d];
            nbr_[6 * c + 2 * d] = static_cast<std::uint32_t>(raw(lo));
            nbr_[6 * c + 2 * d + 1] = static_cast<std::uint32_t>(raw(hi));
          }
        }
  }
  [[nodiscard]] std::size_t raw(const std::array<int, 3>& p) const noexcept {
    return static_cast<std::size_t>(p[0]) +
           static_cast<std::size_t>(pad_[0]) * (static_cast<std::size_t>(p[1]) + static_cast<std::size_t>(pad_[1]) * static_cast<std::size_t>(p[2]));
  }

  std::array<int, 3> lo_{0, 0, 0}, n_{}, pad_{};
  bool block_;
  std::vector<std::uint32_t> nbr_;
};

// A face field in a layout's storage.
inline FaceField make_face_field(const CellLayout& l, double value = 0.0) {
  return {std::vector<double>(l.size(), value), std::vector<double>(l.size(), value), std::vector<double>(l.size(), value)};
}

}  // namespace cgcm::gas
