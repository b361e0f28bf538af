#pragma once
// Cell list + Verlet (half) neighbour list with a skin. Pairs are stored per owned
// particle i in CSR form (first[i] .. first[i+1]); a partner j is either an owned
// particle with j > i or a ghost whose owner's id is larger than id[i]. Since every
// periodic contact has exactly two image pairs (i, ghost of k) and (k, ghost of i), the
// id rule keeps exactly one of them: each physical pair is listed once (Newton's third
// law is applied in the kernel, ghost forces are folded back onto their owners).
#include <cstdint>
#include <vector>

#include "solver/dem/particles.hpp"
#include "solver/dem/periodic_box.hpp"

namespace cgcm::dem {

class NeighbourList {
 public:
  // List every pair with centre distance < range_factor (r_i + r_j) + skin.
  void build(const Particles& p, double range_factor, double skin);

  [[nodiscard]] const std::vector<std::uint32_t>& first() const noexcept { return first_; }
  [[nodiscard]] const std::vector<std::uint32_t>& partner() const noexcept { return partner_; }
  [[nodiscard]] std::size_t n_pairs() const noexcept { return partner_.size(); }

 private:
  std::vector<std::uint32_t> first_, partner_;
  std::vector<std::uint32_t> cell_start_, cell_entries_, entry_cell_;
};

// Order of the owned particles by cell (z-major, x fastest) on a grid of cells no
// smaller than `cell`, for cache locality of the force loop. new[k] = old[order[k]].
[[nodiscard]] std::vector<std::uint32_t> cell_sort_order(const Particles& p, const PeriodicBox& box,
                                                         double cell);

}  // namespace cgcm::dem
