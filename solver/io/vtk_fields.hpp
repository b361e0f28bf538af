#pragma once
// Eulerian cell fields as VTK ImageData (.vti): a generic writer for any set of named
// scalar/vector cell arrays on a uniform grid (phi, u_g, u_s, p_g, T, div u_s, stress
// components, ...); binary appended, zlib-compressed, written atomically.
#include <filesystem>
#include <span>

#include "solver/io/cell_fields.hpp"
#include "solver/io/vtk_frame.hpp"

namespace cgcm::io {

// Arrays are cell data (one value or 3-vector per cell); the image has (nx+1, ny+1, nz+1)
// points spanning origin .. origin + n * spacing. Throws std::invalid_argument for fields
// that do not fit the grid, IoError when writing fails.
void write_fields_vti(const std::filesystem::path& file, const CellGrid& grid, std::span<const FieldView> fields,
                      const VtkFrame& frame, bool durable = true);

}  // namespace cgcm::io
