#pragma once
// The identity attributes every cgcm HDF5 file carries on its root group, and the
// overwrite rule built on them: a file may be replaced by the run that wrote it, never by
// another run unless the caller asks (overwrite_foreign).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "solver/io/hdf5_handles.hpp"
#include "solver/io/run_info.hpp"
#include "solver/math/vec3.hpp"

namespace cgcm::io {

struct FileIdentity {
  std::string format;             // "cgcm-snapshot" or "cgcm-checkpoint"
  std::uint64_t format_version = 0;
  std::string cgcm_version;       // version of the cgcm that wrote the file
  RunInfo run;
};

// FNV-1a 64 of scene_text (hash_text), checked by read_identity when present.
inline constexpr const char* scene_text_checksum = "scene_text_fnv1a64";

// Root attributes format, format_version, cgcm_version (this build), run_id, scene_text,
// scene_hash, scene_text_fnv1a64.
void write_identity(const h5::Node& root, std::string_view format, std::uint64_t format_version, const RunInfo& run);
// Reads them back; a file without them, of another format or of a newer format version
// throws IoError ("not a cgcm snapshot file ...").
[[nodiscard]] FileIdentity read_identity(const h5::Node& root, std::string_view expected_format,
                                         std::uint64_t max_format_version);

// The root header every snapshot and checkpoint starts with: the identity, then the
// simulated time, DEM step and box (root attributes time, dt, step, box_length). The one
// reader of it for both formats; the writers add their attributes in their own order
// (the attribute creation order is part of the byte layout, and a checkpoint interleaves
// skin and rebuilds), so writing stays with them, through write_box_length.
struct FileHeader {
  FileIdentity identity;
  double time = 0.0;  // [s]
  double dt = 0.0;    // [s]
  std::uint64_t step = 0;
  cgcm::Vec3 box_length{};  // [m]
};
// read_identity, then time, dt, step and box_length (IoError naming the attribute).
[[nodiscard]] FileHeader read_header(const h5::Node& root, std::string_view expected_format,
                                     std::uint64_t max_format_version);
// read_header of a file on disk, opened by the calling process alone (IoError naming the file).
[[nodiscard]] FileHeader read_file_header(const std::filesystem::path& file, std::string_view expected_format,
                                          std::uint64_t max_format_version);
// Root attribute box_length, float64 (3,): L_x, L_y, L_z.
void write_box_length(const h5::Node& root, const cgcm::Vec3& box_length);

// run_id of an existing cgcm HDF5 file; nullopt if it cannot be read or has none.
[[nodiscard]] std::optional<std::string> hdf5_file_run_id(const std::filesystem::path& file);

// Throws IoError if `file` exists and does not belong to run_id (unless overwrite_foreign).
void check_may_overwrite(const std::filesystem::path& file, const std::string& run_id, bool overwrite_foreign);

}  // namespace cgcm::io
