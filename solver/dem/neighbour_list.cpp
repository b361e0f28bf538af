#include "solver/dem/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cgcm::dem {

CellGrid neighbour_grid(const Vec3& lo, const Vec3& hi, double ghost_cut, double cell) {
  CellGrid g;
  for (int d = 0; d < 3; ++d) {
    g.lo[d] = lo[d] - ghost_cut;
    const double extent = (hi[d] - lo[d]) + 2.0 * ghost_cut;
    // cap the cell count so that a tiny cell over a huge box cannot exhaust memory
    g.n[d] = std::clamp(static_cast<int>(extent / cell), 1, 1024);
    g.inv_cell[d] = g.n[d] / extent;
  }
  return g;
}

void NeighbourList::build(const Particles& p, const CellGrid& g, double range_factor, double skin) {
  const std::size_t n_all = p.size();
  const std::size_t n_own = p.n_owned;
  first_.assign(n_own + 1, 0);
  partner_.clear();
  if (n_own == 0) return;
  const std::size_t n_cells = g.size();

  // owned: contiguous per cell (sorted); ghosts: counting sort into their own cell lists.
  // Only the build needs them: locals, so that no per-cell array outlives it.
  std::vector<std::uint32_t> owned_start(n_cells + 1, 0), ghost_start(n_cells + 1, 0);
  std::vector<std::uint32_t> ghost_entries(n_all - n_own), fill;
  for (std::size_t i = 0; i < n_own; ++i) ++owned_start[g.index(p.x[i]) + 1];
  for (std::size_t c = 0; c < n_cells; ++c) owned_start[c + 1] += owned_start[c];
  for (std::size_t i = 1; i < n_own; ++i)
    if (g.index(p.x[i]) < g.index(p.x[i - 1]))
      throw std::logic_error("NeighbourList::build: owned particles are not in cell order");
  for (std::size_t i = n_own; i < n_all; ++i) ++ghost_start[g.index(p.x[i]) + 1];
  for (std::size_t c = 0; c < n_cells; ++c) ghost_start[c + 1] += ghost_start[c];
  fill.assign(ghost_start.begin(), ghost_start.end() - 1);
  for (std::size_t i = n_own; i < n_all; ++i) ghost_entries[fill[g.index(p.x[i])]++] = static_cast<std::uint32_t>(i);
  std::vector<std::uint32_t>().swap(fill);

  const Vec3* x = p.x.data();
  const double* rad = p.radius.data();
  partner_.reserve(n_own * 4);
  for (std::size_t i = 0; i < n_own; ++i) {
    const Vec3 xi = x[i];
    const double ri = rad[i];
    const std::uint32_t idi = p.id[i];
    const int cx = g.coord(xi.x, 0), cy = g.coord(xi.y, 1), cz = g.coord(xi.z, 2);
    const std::size_t ci = (static_cast<std::size_t>(cz) * g.n[1] + cy) * g.n[0] + cx;
    const auto consider = [&](std::uint32_t j) {
      const double cut = range_factor * (ri + rad[j]) + skin;
      if (norm2(xi - x[j]) < cut * cut) partner_.push_back(j);
    };
    for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, g.n[2] - 1); ++z)
      for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, g.n[1] - 1); ++y)
        for (int xx = std::max(cx - 1, 0); xx <= std::min(cx + 1, g.n[0] - 1); ++xx) {
          const std::size_t c = (static_cast<std::size_t>(z) * g.n[1] + y) * g.n[0] + xx;
          if (c > ci) {  // forward cell: every owned entry has j > i
            for (std::uint32_t j = owned_start[c]; j < owned_start[c + 1]; ++j) consider(j);
          } else if (c == ci) {
            for (std::uint32_t j = static_cast<std::uint32_t>(i) + 1; j < owned_start[c + 1]; ++j) consider(j);
          }
          for (std::uint32_t k = ghost_start[c]; k < ghost_start[c + 1]; ++k) {
            const std::uint32_t j = ghost_entries[k];
            if (p.id[j] > idi) consider(j);
          }
        }
    first_[i + 1] = static_cast<std::uint32_t>(partner_.size());
  }
}

std::vector<std::uint32_t> cell_sort_order(const Particles& p, const CellGrid& g) {
  const std::size_t n_cells = g.size();
  std::vector<std::uint32_t> start(n_cells + 1, 0), cell_of(p.n_owned), order(p.n_owned);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    cell_of[i] = g.index(p.x[i]);
    ++start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) start[c + 1] += start[c];
  for (std::size_t i = 0; i < p.n_owned; ++i) order[start[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  return order;
}

void NeighbourList::assign(std::vector<std::uint32_t> first, std::vector<std::uint32_t> partner) {
  if (first.empty() || first.front() != 0 || first.back() != partner.size() ||
      !std::is_sorted(first.begin(), first.end()))
    throw std::invalid_argument("NeighbourList::assign: not a CSR list (first must rise from 0 to the partner count)");
  first_ = std::move(first);
  partner_ = std::move(partner);
}

}  // namespace cgcm::dem
