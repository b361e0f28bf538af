#include "solver/dem/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cgcm::dem {

namespace {

struct Grid {
  Vec3 lo;
  double inv_cell[3];
  int n[3];
  [[nodiscard]] int coord(double x, int d) const noexcept {
    const int c = static_cast<int>((x - lo[d]) * inv_cell[d]);
    return std::clamp(c, 0, n[d] - 1);
  }
  [[nodiscard]] std::uint32_t index(const Vec3& x) const noexcept {
    return static_cast<std::uint32_t>((coord(x.z, 2) * n[1] + coord(x.y, 1)) * n[0] + coord(x.x, 0));
  }
};

Grid make_grid(const Vec3& lo, const Vec3& hi, double cell) {
  Grid g{};
  g.lo = lo;
  for (int d = 0; d < 3; ++d) {
    const double extent = std::max(hi[d] - lo[d], cell);
    // cap the cell count so that a tiny cell over a huge box cannot exhaust memory
    g.n[d] = std::clamp(static_cast<int>(extent / cell), 1, 1024);
    g.inv_cell[d] = g.n[d] / extent;
  }
  return g;
}

}  // namespace

void NeighbourList::build(const Particles& p, double range_factor, double skin) {
  const std::size_t n_all = p.size();
  const std::size_t n_own = p.n_owned;
  first_.assign(n_own + 1, 0);
  partner_.clear();
  if (n_own == 0) return;

  Vec3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  Vec3 hi{-lo.x, -lo.y, -lo.z};
  double r_max = 0.0;
  for (std::size_t i = 0; i < n_all; ++i) {
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], p.x[i][d]);
      hi[d] = std::max(hi[d], p.x[i][d]);
    }
    r_max = std::max(r_max, p.radius[i]);
  }
  const double cut_max = range_factor * 2.0 * r_max + skin;
  const Grid g = make_grid(lo, hi, cut_max);
  const std::size_t n_cells = static_cast<std::size_t>(g.n[0]) * g.n[1] * g.n[2];

  // counting sort of all entries into cells
  cell_start_.assign(n_cells + 1, 0);
  entry_cell_.resize(n_all);
  for (std::size_t i = 0; i < n_all; ++i) {
    entry_cell_[i] = g.index(p.x[i]);
    ++cell_start_[entry_cell_[i] + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_entries_.resize(n_all);
  {
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n_all; ++i) cell_entries_[fill[entry_cell_[i]]++] = static_cast<std::uint32_t>(i);
  }

  partner_.reserve(n_own * 8);
  for (std::size_t i = 0; i < n_own; ++i) {
    const Vec3 xi = p.x[i];
    const double ri = p.radius[i];
    const std::uint32_t idi = p.id[i];
    const int cx = g.coord(xi.x, 0), cy = g.coord(xi.y, 1), cz = g.coord(xi.z, 2);
    for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, g.n[2] - 1); ++z)
      for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, g.n[1] - 1); ++y)
        for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, g.n[0] - 1); ++x) {
          const std::size_t c = (static_cast<std::size_t>(z) * g.n[1] + y) * g.n[0] + x;
          for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
            const std::uint32_t j = cell_entries_[k];
            if (j < n_own ? j <= i : p.id[j] <= idi) continue;
            const double cut = range_factor * (ri + p.radius[j]) + skin;
            if (norm2(xi - p.x[j]) < cut * cut) partner_.push_back(j);
          }
        }
    first_[i + 1] = static_cast<std::uint32_t>(partner_.size());
  }
}

std::vector<std::uint32_t> cell_sort_order(const Particles& p, const PeriodicBox& box, double cell) {
  const Grid g = make_grid({0.0, 0.0, 0.0}, box.length, cell);
  const std::size_t n_cells = static_cast<std::size_t>(g.n[0]) * g.n[1] * g.n[2];
  std::vector<std::uint32_t> start(n_cells + 1, 0), cell_of(p.n_owned), order(p.n_owned);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    cell_of[i] = g.index(p.x[i]);
    ++start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) start[c + 1] += start[c];
  for (std::size_t i = 0; i < p.n_owned; ++i) order[start[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  return order;
}

}  // namespace cgcm::dem
