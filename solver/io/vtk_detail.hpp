#pragma once
// The VTK objects behind the .vtp and .vti writers (vtk_writers.cpp), for the writers of a
// decomposed run's pieces (solver/parallel/parallel_vtk.*): one list of point and cell
// arrays and one writer configuration, so a serial file and a parallel piece cannot drift.
// Includes VTK headers: only for targets that link VTK themselves.
#include <vtkImageData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLWriter.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>

#include "solver/dem/particles.hpp"
#include "solver/io/cell_fields.hpp"
#include "solver/io/vtk_frame.hpp"

namespace cgcm::io::vtk_detail {

// The owned particles as vertices with the point arrays of vtk_particles.hpp and the frame
// in the field data. Throws IoError (naming `file`) when coordination has not one value per
// owned particle.
[[nodiscard]] vtkSmartPointer<vtkPolyData> particles_polydata(const std::filesystem::path& file,
                                                              const dem::Particles& particles,
                                                              std::span<const std::uint32_t> coordination,
                                                              const VtkFrame& frame);

// The cells [first, first + grid.n) of an image whose cell (0, 0, 0) has its lower corner at
// grid.origin: point extent [first, first + n] per axis, so a block of a larger grid keeps
// the whole grid's indices (a piece of a .pvti). `fields` cover the block (validate_fields
// against grid). first = 0 is the whole grid of a serial .vti.
[[nodiscard]] vtkSmartPointer<vtkImageData> fields_imagedata(const CellGrid& grid, const std::array<std::size_t, 3>& first,
                                                             std::span<const FieldView> fields, const VtkFrame& frame);

// Binary appended (raw), zlib, 64-bit block headers: every cgcm VTK data file's encoding.
void configure(vtkXMLWriter* writer);

// Write `tmp` with `writer` (its input set); throws IoError naming `final` when VTK fails.
void run_writer(vtkXMLWriter* writer, const std::filesystem::path& tmp, const std::filesystem::path& final);

}  // namespace cgcm::io::vtk_detail
