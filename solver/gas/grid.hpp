#pragma once
// Uniform, triply periodic Cartesian grid with a MAC (staggered) layout:
//   cell (i,j,k) occupies [i h, (i+1) h) x [j h, (j+1) h) x [k h, (k+1) h);
//   scalars (p_g'', eps, phi) live at cell centres ((i+1/2) h, (j+1/2) h, (k+1/2) h);
//   velocity component d lives on the LOWER d-face of the cell: u_x(i,j,k) at (i h, (j+1/2) h, (k+1/2) h).
// All fields of one grid share the linear index c = i + nx (j + ny k) (x fastest); a face
// field for component d uses the index of the cell whose lower d-face it is.
#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "solver/math/vec3.hpp"

namespace cgcm::gas {


class Grid {
 public:
  // n[d] >= 1 cells per direction, cubic cells of edge h [m] (paper: h = 3 d).
  Grid(int nx, int ny, int nz, double h) : n_{nx, ny, nz}, h_(h) {
    if (nx < 1 || ny < 1 || nz < 1) throw std::invalid_argument("gas::Grid: need at least one cell per direction");
    if (!(h > 0.0)) throw std::invalid_argument("gas::Grid: cell size must be > 0");
    const std::size_t nc = cells();
    if (nc > std::size_t{0xffffffffu}) throw std::invalid_argument("gas::Grid: too many cells");
    nbr_.resize(6 * nc);
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const std::size_t c = index(i, j, k);
          const std::array<int, 3> ijk{i, j, k};
          for (int d = 0; d < 3; ++d) {
            std::array<int, 3> lo = ijk, hi = ijk;
            lo[d] = (ijk[d] + n_[d] - 1) % n_[d];
            hi[d] = (ijk[d] + 1) % n_[d];
            nbr_[6 * c + 2 * static_cast<std::size_t>(d)] = static_cast<std::uint32_t>(index(lo[0], lo[1], lo[2]));
            nbr_[6 * c + 2 * static_cast<std::size_t>(d) + 1] = static_cast<std::uint32_t>(index(hi[0], hi[1], hi[2]));
          }
        }
  }

  [[nodiscard]] int n(int d) const noexcept { return n_[static_cast<std::size_t>(d)]; }
  [[nodiscard]] const std::array<int, 3>& dims() const noexcept { return n_; }
  [[nodiscard]] double h() const noexcept { return h_; }
  [[nodiscard]] std::size_t cells() const noexcept {
    return static_cast<std::size_t>(n_[0]) * static_cast<std::size_t>(n_[1]) * static_cast<std::size_t>(n_[2]);
  }
  [[nodiscard]] double cell_volume() const noexcept { return h_ * h_ * h_; }
  [[nodiscard]] double length(int d) const noexcept { return n(d) * h_; }
  [[nodiscard]] double volume() const noexcept { return static_cast<double>(cells()) * cell_volume(); }

  // i, j, k must already lie in [0, n).
  [[nodiscard]] std::size_t index(int i, int j, int k) const noexcept {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(n_[0]) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(n_[1]) * static_cast<std::size_t>(k));
  }
  // Periodic neighbour of cell c one step down (c - e_d) or up (c + e_d) in direction d.
  [[nodiscard]] std::size_t lower(std::size_t c, int d) const noexcept { return nbr_[6 * c + 2 * static_cast<std::size_t>(d)]; }
  [[nodiscard]] std::size_t upper(std::size_t c, int d) const noexcept { return nbr_[6 * c + 2 * static_cast<std::size_t>(d) + 1]; }

  // Position of the node of `location` (0..2: lower face of component d; 3: cell centre) for cell (i,j,k).
  [[nodiscard]] Vec3 node(int location, int i, int j, int k) const noexcept {
    const std::array<int, 3> ijk{i, j, k};
    Vec3 x{};
    for (int d = 0; d < 3; ++d) x[static_cast<std::size_t>(d)] = (ijk[static_cast<std::size_t>(d)] + node_offset(location, d)) * h_;
    return x;
  }
  // Offset, in cells, of a node of `location` from the lower cell corner along d.
  [[nodiscard]] static constexpr double node_offset(int location, int d) noexcept { return location == d ? 0.0 : 0.5; }

 private:
  std::array<int, 3> n_;
  double h_;
  std::vector<std::uint32_t> nbr_;
};

// Node locations of the MAC grid.
inline constexpr int kFaceX = 0, kFaceY = 1, kFaceZ = 2, kCellCentre = 3;

using ScalarField = std::vector<double>;                 // one value per cell
using FaceField = std::array<std::vector<double>, 3>;    // component d on the lower d-faces

inline FaceField make_face_field(const Grid& g, double value = 0.0) {
  return {std::vector<double>(g.cells(), value), std::vector<double>(g.cells(), value), std::vector<double>(g.cells(), value)};
}

}  // namespace cgcm::gas
