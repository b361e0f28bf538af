#pragma once
// A periodic Cartesian block decomposition of the box over MPI processes (MPI_Cart_create,
// periodic on every axis): process (c_x, c_y, c_z) of an n_x x n_y x n_z grid owns
// [plane(c), plane(c + 1)) on each axis. With a gas grid of N_d cells along d the planes
// lie on cell faces, plane(k) = m_k L / N_d with m_k = floor(k N_d / n_d), so that the
// particles and the gas cells of a process are the same block (one layout for both
// phases: mapping and interpolation stay local to a process); without one, plane(k) = k L / n_d.
#include <mpi.h>

#include <array>
#include <string>

#include "solver/dem/halo.hpp"
#include "solver/math/vec3.hpp"
#include "solver/parallel/load_balance.hpp"

namespace cgcm::parallel {

// The processor grid for `processes` over a box of lengths `box` that minimises the area
// of one subdomain's faces (so the halo volume; LAMMPS' procs2box does the same). Ties go
// to the fewest cuts along x, then along y (a fluidized bed's z, along gravity, is cut first).
// With cells given, no axis gets more processes than cells.
//
// sheared: a Lees-Edwards scene (u_x = gamma_dot (z - L_z/2), periodic_box.hpp), whose grid
// leaves x, the flow direction, uncut (one process along x). The images across the sliding z
// faces sit at x +- delta, delta = gamma_dot L_z t growing without bound; with x cut, the
// process holding the partners of a particle at a z face would change as delta grows, and a
// swap could no longer name its neighbour at the build. With x whole, the z neighbours of a
// process are fixed, and its images across the sliding faces are the serial ones of its y-z
// block (MpiHalo).
[[nodiscard]] std::array<int, 3> choose_grid(int processes, const Vec3& box, std::array<int, 3> cells = {0, 0, 0},
                                             bool sheared = false);

// The first cell of grid coordinate k of n along an axis of `cells` gas cells (k = n: cells).
[[nodiscard]] constexpr int first_cell(int k, int cells, int n) noexcept {
  return static_cast<int>(static_cast<long long>(k) * cells / n);
}

// Throws std::invalid_argument (naming the axis, the sizes and the largest usable process
// count) when the cut planes of a grid over `box` cannot serve an interaction range ghost_cut
// with one exchange per face: a subdomain narrower than ghost_cut, or (one process along an
// axis) a box shorter than twice it.
void check_subdomains(const Planes& planes, const Vec3& box, double ghost_cut);

// The message of the refusal of a grid that cuts x in a Lees-Edwards scene (Decomposition,
// MpiHalo): the grid and the reason.
[[nodiscard]] std::string sheared_grid_error(const std::array<int, 3>& grid);

class Decomposition {
 public:
  // The processes of `comm` over `box`; grid {0, 0, 0} is chosen by choose_grid, otherwise
  // its product must be the number of processes. cells: the gas grid whose faces carry the
  // cut planes ({0, 0, 0}: none). planes: other cut planes than the even ones (e.g.
  // balanced_planes; every process must give the same), on the gas cell faces when cells
  // are given. sheared: a Lees-Edwards scene, whose grid leaves x uncut (choose_grid).
  // std::invalid_argument for a grid that does not hold the processes, more processes than
  // cells on an axis, planes that do not fit the grid and box, or (sheared) a grid that cuts x.
  Decomposition(MPI_Comm comm, const Vec3& box, std::array<int, 3> grid = {0, 0, 0},
                std::array<int, 3> cells = {0, 0, 0}, const Planes* planes = nullptr, bool sheared = false);
  ~Decomposition();
  Decomposition(const Decomposition&) = delete;
  Decomposition& operator=(const Decomposition&) = delete;

  [[nodiscard]] MPI_Comm comm() const noexcept { return cart_; }
  [[nodiscard]] int rank() const noexcept { return rank_; }
  [[nodiscard]] int size() const noexcept { return size_; }
  [[nodiscard]] const Vec3& box() const noexcept { return box_; }
  [[nodiscard]] const std::array<int, 3>& grid() const noexcept { return grid_; }
  [[nodiscard]] const std::array<int, 3>& coords() const noexcept { return coords_; }
  // The rank of the neighbour below (dir 0) or above (dir 1) along axis d (periodic; this
  // process itself when the grid has one process along d).
  [[nodiscard]] int neighbour(int d, int dir) const noexcept { return neighbour_[d][dir]; }
  // Cut plane k along axis d (k = 0 .. n_d): one table every process shares, so a position
  // belongs to exactly one process.
  [[nodiscard]] double plane(int d, int k) const noexcept { return planes_.at[static_cast<std::size_t>(d)][static_cast<std::size_t>(k)]; }
  [[nodiscard]] const Planes& planes() const noexcept { return planes_; }
  // With a gas grid: the first cell of grid coordinate k along d (k = n_d: N_d), and the
  // cells [first, last) of this process along d.
  [[nodiscard]] int cell_plane(int d, int k) const noexcept;
  [[nodiscard]] std::array<int, 2> cell_range(int d) const noexcept {
    return {cell_plane(d, coords_[d]), cell_plane(d, coords_[d] + 1)};
  }
  [[nodiscard]] const std::array<int, 3>& cells() const noexcept { return cells_; }
  // The grid coordinate along d that owns coordinate x_d of a position inside the box.
  [[nodiscard]] int owner_coord(int d, double x_d) const noexcept;
  [[nodiscard]] dem::Subdomain subdomain() const noexcept { return sub_; }
  [[nodiscard]] bool owns(const Vec3& x) const noexcept;

 private:
  MPI_Comm cart_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
  Vec3 box_;
  std::array<int, 3> grid_{1, 1, 1}, coords_{0, 0, 0}, cells_{0, 0, 0};
  Planes planes_;
  void validate_planes() const;
  int neighbour_[3][2] = {};
  dem::Subdomain sub_;
};

}  // namespace cgcm::parallel
