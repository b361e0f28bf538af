#pragma once
// What every VTK data file of a run carries in its field data: "TimeValue" (ParaView's
// name for a file's time, [s]), "step" and "run_id".
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace cgcm::io {

struct VtkFrame {
  double time = 0.0;       // [s]
  std::uint64_t step = 0;  // DEM step count
  std::string run_id;      // RunInfo::run_id
};

// The run_id stored in a .vtp, .vti, .pvtp or .pvti file written by cgcm (read with VTK's XML
// readers); nullopt when the file cannot be read or has none (a foreign file).
[[nodiscard]] std::optional<std::string> vtk_file_run_id(const std::filesystem::path& file);

}  // namespace cgcm::io
