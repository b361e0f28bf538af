#pragma once
// How evenly a processor grid shares a particle state: per-process particle counts with the
// even cut planes of Decomposition, and with the planes along one axis moved so that the
// slabs hold equal loads (LAMMPS' `balance shift`; a fluidized bed's clusters and slugs
// gather particles along gravity). Pure functions of positions, without MPI, so that
// `cgcm info SCENE --ranks N --from RUN` can measure the imbalance of stored snapshots.
#include <array>
#include <span>
#include <vector>

#include "solver/math/vec3.hpp"

namespace cgcm::parallel {

// The cut planes of a processor grid, per axis: planes[d][k] for k = 0 .. n_d (0 and L_d at
// the ends).
struct Planes {
  std::array<std::vector<double>, 3> at;
  // The grid coordinate along d whose slab [at[k], at[k + 1]) holds x_d (x_d inside the box).
  [[nodiscard]] int owner(int d, double x_d) const noexcept;
};

// Decomposition's planes: on gas cell faces (first_cell) when cells[d] > 0, else k L_d / n_d.
[[nodiscard]] Planes even_planes(const std::array<int, 3>& grid, const Vec3& box, const std::array<int, 3>& cells);

// `planes` with the planes along `axis` moved to cut the slabs' particle counts as evenly as
// possible: placed on the gas cell faces along the axis (or on 64 n_d uniform layers when
// there is no gas grid), every slab at least min_width thick (the ghost range), the largest
// slab count minimised exactly (linear partition by dynamic programming).
[[nodiscard]] Planes balanced_planes(Planes planes, const Vec3& box, const std::array<int, 3>& cells, int axis,
                                     std::span<const Vec3> positions, double min_width);
// The same from the particle count of each layer along `axis` (layer_counts; summed over the
// processes of a run, so no process needs every position).
[[nodiscard]] Planes balanced_planes(Planes planes, const Vec3& box, const std::array<int, 3>& cells, int axis,
                                     std::span<const long> layer_counts, double min_width);
// The layers balanced_planes cuts on (the gas cells along `axis`, or 64 per slab without a
// gas grid), and how many of `positions` lie in each.
[[nodiscard]] int balance_layers(const Planes& planes, const std::array<int, 3>& cells, int axis) noexcept;
[[nodiscard]] std::vector<long> layer_counts(const Planes& planes, const Vec3& box, const std::array<int, 3>& cells,
                                             int axis, std::span<const Vec3> positions);

// Particles per process (x fastest over the grid), and the largest over the mean.
struct Load {
  std::vector<long> counts;
  double max_over_mean = 1.0;
};
[[nodiscard]] Load load(const Planes& planes, std::span<const Vec3> positions);

}  // namespace cgcm::parallel
