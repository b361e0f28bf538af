#pragma once
// The periodic mapping mesh on which particle data are coarse-grained (Gu et al. 2019,
// section 2.2 and appendix C: cell size 3 d by default, 4 d and 5 d for figure 20).
//
// The box [0, L) is cut into n_a = max(3, round(L_a / (cells_per_d * d))) cells per
// direction, so the spacing h_a = L_a / n_a is the requested size rounded to fit the box
// exactly (periodicity needs whole cells). Three cells per direction at least, so the
// central differences of cell_fields.hpp see three distinct cells.
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "solver/math/vec3.hpp"
#include "solver/io/cell_fields.hpp"

namespace cgcm::analysis {

using cgcm::Vec3;

// One contribution of a particle to a cell: weight w (fraction of the particle's volume
// attributed to the cell, the weights of one particle sum to 1).
struct CellWeight {
  std::size_t cell = 0;
  double weight = 0.0;
};

// Trilinear interpolation stencil from cell centres: 8 cells and their weights (sum 1).
struct Stencil {
  std::array<std::size_t, 8> cell{};
  std::array<double, 8> weight{};
};

class MappingMesh {
 public:
  // box: periodic box lengths [m]; cell_size: requested cell edge [m] (e.g. 3 d).
  // Throws std::invalid_argument for non-positive sizes.
  MappingMesh(Vec3 box, double cell_size);

  [[nodiscard]] const std::array<std::size_t, 3>& n() const noexcept { return n_; }
  [[nodiscard]] const std::array<double, 3>& spacing() const noexcept { return h_; }
  [[nodiscard]] const Vec3& box() const noexcept { return box_; }
  [[nodiscard]] std::size_t n_cells() const noexcept { return n_[0] * n_[1] * n_[2]; }
  [[nodiscard]] double cell_volume() const noexcept { return h_[0] * h_[1] * h_[2]; }

  // Cell (i, j, k) -> i + nx (j + ny k), the order of cgcm_io's CellGrid / VTK.
  [[nodiscard]] std::size_t index(std::size_t i, std::size_t j, std::size_t k) const noexcept {
    return i + n_[0] * (j + n_[1] * k);
  }
  [[nodiscard]] std::array<std::size_t, 3> ijk(std::size_t cell) const noexcept {
    return {cell % n_[0], (cell / n_[0]) % n_[1], cell / (n_[0] * n_[1])};
  }
  // Neighbour of `cell` shifted by `offset` cells along `axis`, periodic.
  [[nodiscard]] std::size_t neighbour(std::size_t cell, int axis, long offset) const noexcept;
  // Cell holding point x (x wrapped periodically first).
  [[nodiscard]] std::size_t cell_of(Vec3 x) const noexcept;
  [[nodiscard]] Vec3 cell_centre(std::size_t cell) const noexcept;
  // Trilinear weights from the 8 surrounding cell centres, periodic.
  [[nodiscard]] Stencil trilinear(Vec3 x) const noexcept;

  [[nodiscard]] io::CellGrid grid() const noexcept;

 private:
  Vec3 box_{};
  std::array<std::size_t, 3> n_{1, 1, 1};
  std::array<double, 3> h_{1, 1, 1};
};

// Particle -> cell mapping (README "phi: particle -> cell mapping").
enum class Mapping {
  centre,   // the whole particle goes to the cell holding its centre
  divided,  // the sphere is cut into 28 equal-volume parts (2 shells x 14 directions, as
            // CFDEMcoupling's "divided" void fraction), each part to the cell holding it
};

// The weights of one particle of radius r at x (sum exactly 1; a cell hit by several parts
// appears once).
void particle_weights(const MappingMesh& mesh, Mapping mapping, Vec3 x, double r, std::vector<CellWeight>& out);

}  // namespace cgcm::analysis
