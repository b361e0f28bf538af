#pragma once
// Particles as VTK PolyData (.vtp): one vertex per owned particle (ghost images are never
// written), double-precision positions [m], point arrays id, radius [m], velocity [m/s],
// angular_velocity [1/s], force [N], coordination_number, material; binary appended,
// zlib-compressed, written atomically (name.tmp + rename).
#include <cstdint>
#include <filesystem>
#include <span>

#include "solver/dem/particles.hpp"
#include "solver/io/vtk_frame.hpp"

namespace cgcm::io {

// coordination: one value per owned particle (coordination_numbers()). Throws IoError.
void write_particles_vtp(const std::filesystem::path& file, const dem::Particles& particles,
                         std::span<const std::uint32_t> coordination, const VtkFrame& frame, bool durable = true);

}  // namespace cgcm::io
