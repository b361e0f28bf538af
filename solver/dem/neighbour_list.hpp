#pragma once
// Cell list + Verlet (half) neighbour list with a skin. Pairs are stored per owned
// particle i in CSR form (first[i] .. first[i+1]); a partner j is either an owned
// particle with j > i or a ghost whose owner's id is larger than id[i]. Since every
// periodic contact has exactly two image pairs (i, ghost of k) and (k, ghost of i), the
// id rule keeps exactly one of them: each physical pair is listed once (Newton's third
// law is applied in the kernel, ghost forces are folded back onto their owners).
//
// The cell grid covers the box plus the ghost shell. Owned particles are sorted by the
// grid's cell index before the build (cell_sort_order), so an owned partner j > i lies
// in i's cell or in one of the 13 "forward" neighbour cells: the owned search uses that
// half stencil, the ghost search the full one.
#include <cstdint>
#include <vector>

#include "solver/dem/particles.hpp"
#include "solver/dem/periodic_box.hpp"

namespace cgcm::dem {

struct CellGrid {
  Vec3 lo;
  double inv_cell[3] = {1, 1, 1};
  int n[3] = {1, 1, 1};
  [[nodiscard]] int coord(double x, int d) const noexcept {
    const int c = static_cast<int>((x - lo[d]) * inv_cell[d]);
    return c < 0 ? 0 : (c >= n[d] ? n[d] - 1 : c);
  }
  [[nodiscard]] std::uint32_t index(const Vec3& x) const noexcept {
    return static_cast<std::uint32_t>((coord(x.z, 2) * n[1] + coord(x.y, 1)) * n[0] + coord(x.x, 0));
  }
  [[nodiscard]] std::size_t size() const noexcept { return static_cast<std::size_t>(n[0]) * n[1] * n[2]; }
};

// Grid over [lo - ghost_cut, hi + ghost_cut) with cells no smaller than `cell`: the box
// [0, L) of a serial run, or one process's subdomain.
[[nodiscard]] CellGrid neighbour_grid(const Vec3& lo, const Vec3& hi, double ghost_cut, double cell);

class NeighbourList {
 public:
  // List every pair with centre distance < range_factor (r_i + r_j) + skin. The owned
  // particles must be in cell_sort_order(grid) order and lie inside the grid.
  void build(const Particles& p, const CellGrid& grid, double range_factor, double skin);
  // Install a list saved from a System (restart): CSR over the owned entries, partners
  // indexing owned + ghost entries. Throws std::invalid_argument if it is not a CSR list.
  void assign(std::vector<std::uint32_t> first, std::vector<std::uint32_t> partner);

  [[nodiscard]] const std::vector<std::uint32_t>& first() const noexcept { return first_; }
  [[nodiscard]] const std::vector<std::uint32_t>& partner() const noexcept { return partner_; }
  [[nodiscard]] std::size_t n_pairs() const noexcept { return partner_.size(); }

 private:
  std::vector<std::uint32_t> first_, partner_;  // the cell lists are build()'s locals, freed after it
};

// Order of the owned particles by grid cell: new[k] = old[order[k]].
[[nodiscard]] std::vector<std::uint32_t> cell_sort_order(const Particles& p, const CellGrid& grid);

}  // namespace cgcm::dem
