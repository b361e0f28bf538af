#pragma once
// Small RAII layer over the HDF5 C API (serial libhdf5). Every failure becomes an IoError
// naming the file, the object path inside it and HDF5's own innermost message; HDF5's
// automatic error printing is silenced while a QuietErrors guard lives.
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "solver/math/vec3.hpp"

namespace cgcm::io::h5 {

// Owns one HDF5 id and closes it with the matching H5?close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer close) noexcept : id_(id), close_(close) {}
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) { reset(); id_ = o.id_; close_ = o.close_; o.id_ = H5I_INVALID_HID; }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }
  void reset() noexcept {
    if (id_ >= 0 && close_ != nullptr) close_(id_);
    id_ = H5I_INVALID_HID;
  }
  // Give up ownership without closing.
  hid_t release() noexcept {
    const hid_t id = id_;
    id_ = H5I_INVALID_HID;
    return id;
  }
  [[nodiscard]] hid_t get() const noexcept { return id_; }
  [[nodiscard]] bool valid() const noexcept { return id_ >= 0; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

// Silences HDF5's automatic error printing on the default stack; restores it on exit.
class QuietErrors {
 public:
  QuietErrors() noexcept;
  ~QuietErrors();
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

// The most specific message on HDF5's default error stack ("" when empty).
[[nodiscard]] std::string last_error();

// A file or group, with the names used in error messages.
struct Node {
  Handle handle;
  std::filesystem::path file;
  std::string path;  // "/" or "/particles"
  [[nodiscard]] hid_t id() const noexcept { return handle.get(); }
  [[nodiscard]] std::string child(std::string_view name) const {
    std::string s = path == "/" ? std::string() : path;
    s += '/';
    s.append(name);
    return s;
  }
};

// A file to write (created or truncated), built in memory; close_file writes it to disk.
[[nodiscard]] Node create_file(const std::filesystem::path& file);
// Open an existing file read-only: a missing file, a file that is not HDF5, or a
// truncated/corrupt one give distinct IoErrors.
[[nodiscard]] Node open_file(const std::filesystem::path& file);
// Flush and close, reporting errors (a destructor cannot); for a created file, this writes it.
void close_file(Node& file);

[[nodiscard]] Node create_group(const Node& parent, std::string_view name);
[[nodiscard]] Node open_group(const Node& parent, std::string_view name);  // IoError "missing group"
[[nodiscard]] bool has_link(const Node& parent, std::string_view name);

// Names of the links in a group, in name order (the order HDF5 lists them by name); an
// IoError "cannot list <what>: <HDF5 message>" naming the group when it cannot be read.
[[nodiscard]] std::vector<std::string> link_names(const Node& group, std::string_view what);
// A dataset as a Node, for reading its attributes; IoError "cannot open dataset (corrupt
// file?): <HDF5 message>". The caller checks it exists (read_dataset / dataset_shape).
[[nodiscard]] Node open_dataset(const Node& parent, std::string_view name);

// Datasets of a fixed element type (float64, uint32, uint64, uint8 little-endian), written
// contiguous, with a "units" string attribute when units is not empty.
template <class T>
void write_dataset(const Node& parent, std::string_view name, std::span<const T> data,
                   const std::vector<hsize_t>& dims, std::string_view units = {});
// Read a dataset whose element type and shape must match: expected_dims entries < 0 match
// any extent; the actual shape is returned through dims_out when given.
template <class T>
[[nodiscard]] std::vector<T> read_dataset(const Node& parent, std::string_view name,
                                          const std::vector<long long>& expected_dims,
                                          std::vector<hsize_t>* dims_out = nullptr);

// Shape of a dataset (IoError when missing).
[[nodiscard]] std::vector<hsize_t> dataset_shape(const Node& parent, std::string_view name);

// (n, 3) float64 datasets from/to Vec3 arrays.
void write_vec3(const Node& parent, std::string_view name, std::span<const cgcm::Vec3> data, std::string_view units);
[[nodiscard]] std::vector<cgcm::Vec3> read_vec3(const Node& parent, std::string_view name, long long n);

// Attributes: scalar float64 / uint64, float64 arrays, UTF-8 strings.
void write_attr(const Node& node, std::string_view name, double value);
void write_attr(const Node& node, std::string_view name, std::uint64_t value);
void write_attr(const Node& node, std::string_view name, std::span<const double> values);
void write_attr(const Node& node, std::string_view name, std::span<const std::uint64_t> values);
void write_attr(const Node& node, std::string_view name, std::string_view value);
[[nodiscard]] bool has_attr(const Node& node, std::string_view name);
[[nodiscard]] double read_attr_double(const Node& node, std::string_view name);
[[nodiscard]] std::uint64_t read_attr_u64(const Node& node, std::string_view name);
[[nodiscard]] std::vector<double> read_attr_doubles(const Node& node, std::string_view name, std::size_t n);
[[nodiscard]] std::vector<std::uint64_t> read_attr_u64s(const Node& node, std::string_view name, std::size_t n);
[[nodiscard]] std::string read_attr_string(const Node& node, std::string_view name);

}  // namespace cgcm::io::h5
