#pragma once
// Eulerian cell fields on a uniform grid, shared by the VTK (.vti) and HDF5 writers.
// Storage order: cell (i, j, k) -> index i + nx (j + ny k) (x fastest, VTK's order); a
// vector field stores its components interleaved: value[c + ncomp * index].
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace cgcm::io {

struct CellGrid {
  std::array<std::size_t, 3> n{1, 1, 1};    // cells per direction (nx, ny, nz)
  std::array<double, 3> origin{0, 0, 0};    // lower corner of cell (0, 0, 0) [m]
  std::array<double, 3> spacing{1, 1, 1};   // cell size (dx, dy, dz) [m]
  [[nodiscard]] std::size_t n_cells() const noexcept { return n[0] * n[1] * n[2]; }
};

// A non-owning view of one field (what the writers take: no copy of solver arrays).
struct FieldView {
  std::string name;                // e.g. "phi", "u_g", "p_g", "T", "div_u_s"
  std::string units;               // e.g. "1", "m/s", "Pa", "m^2/s^2"
  int components = 1;              // 1 (scalar) or 3 (vector)
  std::span<const double> values;  // n_cells * components
};

// An owned field (what the HDF5 reader returns).
struct CellField {
  std::string name;
  std::string units;
  int components = 1;
  std::vector<double> values;
  [[nodiscard]] FieldView view() const { return {name, units, components, values}; }
};

// Throws std::invalid_argument naming the field when its size does not match the grid,
// its component count is not 1 or 3, its name is empty or repeated, or the grid is empty.
void validate_fields(const CellGrid& grid, std::span<const FieldView> fields);

}  // namespace cgcm::io
