#include "solver/io/cell_fields.hpp"

#include <set>
#include <stdexcept>

namespace cgcm::io {

void validate_fields(const CellGrid& grid, std::span<const FieldView> fields) {
  for (int d = 0; d < 3; ++d) {
    if (grid.n[static_cast<std::size_t>(d)] == 0) throw std::invalid_argument("cell grid: zero cells in a direction");
    if (!(grid.spacing[static_cast<std::size_t>(d)] > 0.0))
      throw std::invalid_argument("cell grid: spacing must be > 0 in every direction");
  }
  std::set<std::string> seen;
  for (const FieldView& f : fields) {
    if (f.name.empty()) throw std::invalid_argument("cell field: empty name");
    if (!seen.insert(f.name).second) throw std::invalid_argument("cell field '" + f.name + "' given twice");
    if (f.components != 1 && f.components != 3)
      throw std::invalid_argument("cell field '" + f.name + "': " + std::to_string(f.components) +
                                  " components (allowed: 1 or 3)");
    const std::size_t want = grid.n_cells() * static_cast<std::size_t>(f.components);
    if (f.values.size() != want)
      throw std::invalid_argument("cell field '" + f.name + "': " + std::to_string(f.values.size()) +
                                  " values, the grid needs " + std::to_string(want));
  }
}

}  // namespace cgcm::io
