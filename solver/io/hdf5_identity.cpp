#include "solver/io/hdf5_identity.hpp"

#include "solver/io/error.hpp"

namespace cgcm::io {

namespace fs = std::filesystem;

void write_identity(const h5::Node& root, std::string_view format, std::uint64_t format_version, const RunInfo& run) {
  h5::write_attr(root, "format", format);
  h5::write_attr(root, "format_version", format_version);
  h5::write_attr(root, "cgcm_version", cgcm_version());
  h5::write_attr(root, "run_id", run.run_id);
  h5::write_attr(root, "scene_text", run.scene_text);
  h5::write_attr(root, "scene_hash", run.scene_hash);
  // HDF5 stores an attribute value over 4 KiB (a long scene text) as a "huge" fractal-heap
  // object, which, unlike the rest of the 1.10-format metadata, has no checksum: this one
  // makes a damaged scene text an error instead of a silently different scene.
  h5::write_attr(root, scene_text_checksum, hash_text(run.scene_text));
  if (!run.started_from.empty()) h5::write_attr(root, "started_from", run.started_from);
}

FileIdentity read_identity(const h5::Node& root, std::string_view expected_format, std::uint64_t max_format_version) {
  const std::string want(expected_format);
  if (!h5::has_attr(root, "format"))
    throw IoError(root.file, "/ attribute 'format'", "missing: not a " + want + " file (a foreign HDF5 file?)");
  FileIdentity id;
  id.format = h5::read_attr_string(root, "format");
  if (id.format != want) throw IoError(root.file, "/ attribute 'format'", "is \"" + id.format + "\", expected \"" + want + "\"");
  id.format_version = h5::read_attr_u64(root, "format_version");
  if (id.format_version == 0 || id.format_version > max_format_version)
    throw IoError(root.file, "/ attribute 'format_version'",
                  std::to_string(id.format_version) + " is not supported by this cgcm (reads 1.." +
                      std::to_string(max_format_version) + ")");
  id.cgcm_version = h5::read_attr_string(root, "cgcm_version");
  id.run.run_id = h5::read_attr_string(root, "run_id");
  id.run.scene_text = h5::read_attr_string(root, "scene_text");
  id.run.scene_hash = h5::read_attr_string(root, "scene_hash");
  if (h5::has_attr(root, "started_from")) id.run.started_from = h5::read_attr_string(root, "started_from");
  // optional: files written before it existed have none
  if (h5::has_attr(root, scene_text_checksum)) {
    const std::string stored = h5::read_attr_string(root, scene_text_checksum);
    if (stored != hash_text(id.run.scene_text))
      throw IoError(root.file, "/ attribute 'scene_text'",
                    "does not match its checksum '" + std::string(scene_text_checksum) + "' (corrupt file)");
  }
  return id;
}

FileHeader read_header(const h5::Node& root, std::string_view expected_format, std::uint64_t max_format_version) {
  FileHeader h;
  h.identity = read_identity(root, expected_format, max_format_version);
  h.time = h5::read_attr_double(root, "time");
  h.dt = h5::read_attr_double(root, "dt");
  h.step = h5::read_attr_u64(root, "step");
  const auto box = h5::read_attr_doubles(root, "box_length", 3);
  h.box_length = {box[0], box[1], box[2]};
  return h;
}

FileHeader read_file_header(const fs::path& file, std::string_view expected_format, std::uint64_t max_format_version) {
  h5::QuietErrors quiet;
  const h5::Node root = h5::open_file(file);
  return read_header(root, expected_format, max_format_version);
}

void write_box_length(const h5::Node& root, const cgcm::Vec3& box_length) {
  const double box[3] = {box_length.x, box_length.y, box_length.z};
  h5::write_attr(root, "box_length", std::span<const double>(box));
}

std::optional<std::string> hdf5_file_run_id(const fs::path& file) {
  h5::QuietErrors quiet;
  try {
    h5::Node root = h5::open_file(file);
    if (!h5::has_attr(root, "run_id")) return std::nullopt;
    return h5::read_attr_string(root, "run_id");
  } catch (const IoError&) {
    return std::nullopt;
  }
}

void check_may_overwrite(const fs::path& file, const std::string& run_id, bool overwrite_foreign) {
  std::error_code ec;
  if (overwrite_foreign || !fs::exists(file, ec)) return;
  const auto owner = hdf5_file_run_id(file);
  if (owner && *owner == run_id) return;
  throw IoError(file, "", "refusing to overwrite: " +
                              (owner ? "it belongs to run " + *owner : std::string("it is not a file of a cgcm run")) +
                              "; this run is " + run_id + " (allow overwriting to replace it)");
}

}  // namespace cgcm::io
