#pragma once
// A periodic Cartesian block decomposition of the box over MPI processes (MPI_Cart_create,
// periodic on every axis): process (c_x, c_y, c_z) of an n_x x n_y x n_z grid owns
// [c L / n, (c + 1) L / n) on each axis. The particles use it now; the gas cells are to
// share it (one layout for both phases, so mapping stays local to a process).
#include <mpi.h>

#include <array>

#include "solver/dem/halo.hpp"
#include "solver/math/vec3.hpp"

namespace cgcm::parallel {

// The processor grid for `processes` over a box of lengths `box` that minimises the area
// of one subdomain's faces (so the halo volume; LAMMPS' procs2box does the same). Ties go
// to the fewest cuts along x, then along y (a fluidized bed's z, along gravity, is cut first).
[[nodiscard]] std::array<int, 3> choose_grid(int processes, const Vec3& box);

class Decomposition {
 public:
  // The processes of `comm` over `box`; grid {0, 0, 0} is chosen by choose_grid, otherwise
  // its product must be the number of processes (std::invalid_argument otherwise).
  Decomposition(MPI_Comm comm, const Vec3& box, std::array<int, 3> grid = {0, 0, 0});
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
  // Cut plane k along axis d, k L_d / n_d: the one expression every process uses, so a
  // position belongs to exactly one process.
  [[nodiscard]] double plane(int d, int k) const noexcept;
  // The grid coordinate along d that owns coordinate x_d of a position inside the box.
  [[nodiscard]] int owner_coord(int d, double x_d) const noexcept;
  [[nodiscard]] dem::Subdomain subdomain() const noexcept { return sub_; }
  [[nodiscard]] bool owns(const Vec3& x) const noexcept;

 private:
  MPI_Comm cart_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
  Vec3 box_;
  std::array<int, 3> grid_{1, 1, 1}, coords_{0, 0, 0};
  int neighbour_[3][2] = {};
  dem::Subdomain sub_;
};

}  // namespace cgcm::parallel
