#pragma once
// Small RAII layer over the HDF5 C API. Every failure becomes an IoError naming the file,
// the object path inside it and HDF5's own innermost message; HDF5's automatic error
// printing is silenced while a QuietErrors guard lives. A file is written by one process
// (create_file) or by several together (solver/parallel/parallel_io.cpp: the MPI-IO driver
// on file_access's properties, collective transfers through Node::shared, each process
// writing its Part of every dataset).
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "solver/io/error.hpp"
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

// What the processes that write or read one file together share (solver/parallel): the
// dataset transfer properties (collective MPI-IO), and the outcome of each data transfer,
// agreed among them, so that a failure on one process (a damaged chunk, a full disk) stops
// every process at the same dataset instead of leaving the others waiting in the next
// collective call.
class Shared {
 public:
  virtual ~Shared() = default;
  [[nodiscard]] virtual hid_t transfer() const noexcept = 0;
  // Whether `ok` holds on every process (collective).
  [[nodiscard]] virtual bool all(bool ok) const = 0;
};

// Thrown by a process whose own transfer succeeded when another process sharing the file
// failed at the same dataset (that one throws the IoError that says why).
class FailedElsewhere : public IoError {
 public:
  using IoError::IoError;
};

// A file or group, with the names used in error messages.
struct Node {
  Handle handle;
  std::filesystem::path file;
  std::string path;  // "/" or "/particles"
  // The processes sharing the file (not owned; null: this process alone).
  const Shared* shared = nullptr;
  [[nodiscard]] hid_t id() const noexcept { return handle.get(); }
  [[nodiscard]] std::string child(std::string_view name) const {
    std::string s = path == "/" ? std::string() : path;
    s += '/';
    s.append(name);
    return s;
  }
};

// The file access properties of every cgcm file (the HDF5 1.10 object format, strong
// close), before a file driver is chosen: create_file adds the core driver, a file that
// several processes write together the MPI-IO one.
[[nodiscard]] Handle file_access(const std::filesystem::path& file);
// A file to write (created or truncated), built in memory; close_file writes it to disk.
[[nodiscard]] Node create_file(const std::filesystem::path& file);
// Create (truncate) a file with the given access properties (file_access + a driver).
[[nodiscard]] Node create_file(const std::filesystem::path& file, const Handle& fapl);
// Open an existing file read-only: a missing file, a file that is not HDF5, or a
// truncated/corrupt one give distinct IoErrors. fapl: H5P_DEFAULT, or the MPI-IO driver's.
[[nodiscard]] Node open_file(const std::filesystem::path& file, hid_t fapl = H5P_DEFAULT);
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

// The part of a dataset of shape `dims` that one process writes or reads when several
// share a file: a union of regular hyperslabs (H5Sselect_hyperslab's start, stride, count,
// block), its elements taken in the dataset's row-major order, which is the order of the
// process's values. No hyperslab: none of the dataset (the process still takes part in the
// collective transfer). `whole`: all of it, which is what one process alone writes.
struct Part {
  struct Slab {
    std::vector<hsize_t> start, stride, count, block;
  };
  std::vector<hsize_t> dims;
  std::vector<Slab> slabs;
  bool whole = false;
  [[nodiscard]] static Part all(std::vector<hsize_t> dims);
  // Rows [first, first + n) along the first axis, every element of the others.
  [[nodiscard]] static Part rows(std::vector<hsize_t> dims, hsize_t first, hsize_t n);
  // The number of elements it covers (slabs must not overlap).
  [[nodiscard]] hsize_t size() const;
};

// Datasets of a fixed element type (float64, uint32, uint64, uint8 little-endian), chunked
// with a checksum (chunks from the whole shape, so a file written in parts has the same
// layout), with a "units" string attribute when units is not empty.
template <class T>
void write_dataset(const Node& parent, std::string_view name, std::span<const T> data,
                   const std::vector<hsize_t>& dims, std::string_view units = {});
// Create the dataset of shape part.dims and write this process's part of it (data holds
// part.size() values); every process sharing the file calls it with the same dims and units.
template <class T>
void write_dataset(const Node& parent, std::string_view name, std::span<const T> data, const Part& part,
                   std::string_view units = {});
// Read a dataset whose element type and shape must match: expected_dims entries < 0 match
// any extent; the actual shape is returned through dims_out when given. With a part (whose
// dims must be the actual shape), only its elements, in row-major order.
template <class T>
[[nodiscard]] std::vector<T> read_dataset(const Node& parent, std::string_view name,
                                          const std::vector<long long>& expected_dims,
                                          std::vector<hsize_t>* dims_out = nullptr, const Part* part = nullptr);

// Shape of a dataset (IoError when missing).
[[nodiscard]] std::vector<hsize_t> dataset_shape(const Node& parent, std::string_view name);

// (n, 3) float64 datasets from/to Vec3 arrays; with rows, this process's rows
// [rows.first, + data.size()) of rows.total (every process sharing the file calls it).
struct Rows {
  hsize_t first = 0, count = 0, total = 0;
  [[nodiscard]] static Rows all(hsize_t n) noexcept { return {0, n, n}; }
  // Block `index` of `blocks` near-equal blocks of total rows (what each of several readers takes).
  [[nodiscard]] static Rows share(hsize_t total, int index, int blocks) noexcept;
  // The part of a (total, rest...) dataset; all of it when these are all the rows.
  [[nodiscard]] Part part(const std::vector<hsize_t>& rest = {}) const;
};
void write_vec3(const Node& parent, std::string_view name, std::span<const cgcm::Vec3> data, std::string_view units);
void write_vec3(const Node& parent, std::string_view name, std::span<const cgcm::Vec3> data, std::string_view units,
                const Rows& rows);
[[nodiscard]] std::vector<cgcm::Vec3> read_vec3(const Node& parent, std::string_view name, long long n);
// Rows of an (n, 3) dataset, rows.total = n (< 0 in expected: any).
[[nodiscard]] std::vector<cgcm::Vec3> read_vec3(const Node& parent, std::string_view name, const Rows& rows);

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
