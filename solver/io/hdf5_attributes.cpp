#include "solver/io/hdf5_handles.hpp"

// The attribute half of the HDF5 wrappers (hdf5_handles.hpp): scalar, array and string
// attributes, written with fixed little-endian file types and read back with their dtype
// and size checked, so a damaged or foreign file is an IoError naming the attribute.

#include <string>
#include <vector>

#include "solver/io/error.hpp"
#include "solver/io/hdf5_detail.hpp"

namespace cgcm::io::h5 {

using detail::describe_type, detail::fail, detail::Traits;

namespace {

// H5Aexists / H5Lexists fail (< 0) when the metadata that would hold the name does not
// verify, e.g. a checksum mismatch in dense attribute storage: that is a corrupt file,
// not a missing attribute (nor a foreign file, which is what a missing "format" means).
bool attr_exists(const Node& node, const std::string& n) {
  const htri_t e = H5Aexists(node.id(), n.c_str());
  if (e < 0) fail(node.file, node.path + " attribute '" + n + "'", "cannot look up attribute (corrupt file?)");
  return e > 0;
}

Handle open_attr(const Node& node, std::string_view name) {
  const std::string n(name);
  if (!attr_exists(node, n)) throw IoError(node.file, node.path + " attribute '" + n + "'", "missing attribute");
  Handle a(H5Aopen(node.id(), n.c_str(), H5P_DEFAULT), H5Aclose);
  if (!a.valid()) fail(node.file, node.path + " attribute '" + n + "'", "cannot open attribute");
  return a;
}

// Opens attribute `name` of element type T holding `n` values and reads them into `out`;
// the dtype and count are checked first. `single` words the count error for a scalar.
template <class T>
void read_checked_attr(const Node& node, std::string_view name, std::size_t n, T* out, bool single) {
  const std::string obj = node.path + " attribute '" + std::string(name) + "'";
  Handle a = open_attr(node, name);
  Handle t(H5Aget_type(a.get()), H5Tclose);
  Handle s(H5Aget_space(a.get()), H5Sclose);
  if (!t.valid() || !s.valid()) fail(node.file, obj, "cannot inspect attribute");
  if (H5Tget_class(t.get()) != Traits<T>::cls || H5Tget_size(t.get()) != sizeof(T))
    throw IoError(node.file, obj, "dtype " + describe_type(t.get()) + ", expected " + Traits<T>::name);
  const hssize_t np = H5Sget_simple_extent_npoints(s.get());
  if (np != static_cast<hssize_t>(n))
    throw IoError(node.file, obj, single ? std::string("expected a single value")
                                         : std::to_string(np) + " values, expected " + std::to_string(n));
  if (H5Aread(a.get(), Traits<T>::mem(), out) < 0) fail(node.file, obj, "cannot read attribute");
}

template <class T>
T read_scalar_attr(const Node& node, std::string_view name) {
  T v{};
  read_checked_attr(node, name, 1, &v, true);
  return v;
}

template <class T>
std::vector<T> read_array_attr(const Node& node, std::string_view name, std::size_t n) {
  std::vector<T> v(n);
  read_checked_attr(node, name, n, v.data(), false);
  return v;
}

}  // namespace

namespace {
template <class T>
void write_attr_impl(const Node& node, std::string_view name, const T* values, hsize_t n, bool scalar) {
  const std::string obj = node.path + " attribute '" + std::string(name) + "'";
  Handle space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose);
  if (!space.valid()) fail(node.file, obj, "cannot create dataspace");
  const std::string nm(name);
  Handle a(H5Acreate2(node.id(), nm.c_str(), Traits<T>::file(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a.valid()) fail(node.file, obj, "cannot create attribute");
  if (H5Awrite(a.get(), Traits<T>::mem(), values) < 0) fail(node.file, obj, "cannot write attribute");
}
}  // namespace

void write_attr(const Node& node, std::string_view name, double value) { write_attr_impl(node, name, &value, 1, true); }
void write_attr(const Node& node, std::string_view name, std::uint64_t value) {
  write_attr_impl(node, name, &value, 1, true);
}
void write_attr(const Node& node, std::string_view name, std::span<const double> values) {
  write_attr_impl(node, name, values.data(), values.size(), false);
}
void write_attr(const Node& node, std::string_view name, std::span<const std::uint64_t> values) {
  write_attr_impl(node, name, values.data(), values.size(), false);
}

void write_attr(const Node& node, std::string_view name, std::string_view value) {
  const std::string obj = node.path + " attribute '" + std::string(name) + "'";
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  // fixed-length, NUL-padded UTF-8 (HDF5 needs a size >= 1, so "" is stored as one NUL)
  if (!type.valid() || H5Tset_size(type.get(), value.empty() ? 1 : value.size()) < 0 ||
      H5Tset_strpad(type.get(), H5T_STR_NULLPAD) < 0 || H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0)
    fail(node.file, obj, "cannot make string type");
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  const std::string nm(name);
  Handle a(H5Acreate2(node.id(), nm.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a.valid()) fail(node.file, obj, "cannot create attribute");
  const std::string buf = value.empty() ? std::string(1, '\0') : std::string(value);
  if (H5Awrite(a.get(), type.get(), buf.data()) < 0) fail(node.file, obj, "cannot write attribute");
}

bool has_attr(const Node& node, std::string_view name) { return attr_exists(node, std::string(name)); }

double read_attr_double(const Node& node, std::string_view name) { return read_scalar_attr<double>(node, name); }
std::uint64_t read_attr_u64(const Node& node, std::string_view name) {
  return read_scalar_attr<std::uint64_t>(node, name);
}


std::vector<double> read_attr_doubles(const Node& node, std::string_view name, std::size_t n) {
  return read_array_attr<double>(node, name, n);
}
std::vector<std::uint64_t> read_attr_u64s(const Node& node, std::string_view name, std::size_t n) {
  return read_array_attr<std::uint64_t>(node, name, n);
}

std::string read_attr_string(const Node& node, std::string_view name) {
  const std::string obj = node.path + " attribute '" + std::string(name) + "'";
  Handle a = open_attr(node, name);
  Handle t(H5Aget_type(a.get()), H5Tclose);
  if (!t.valid()) fail(node.file, obj, "cannot inspect attribute");
  if (H5Tget_class(t.get()) != H5T_STRING) throw IoError(node.file, obj, "dtype " + describe_type(t.get()) + ", expected string");
  if (H5Tis_variable_str(t.get()) > 0) {
    Handle mt(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mt.get(), H5T_VARIABLE);
    char* p = nullptr;
    if (H5Aread(a.get(), mt.get(), &p) < 0) fail(node.file, obj, "cannot read attribute");
    std::string s = p ? p : "";
    H5free_memory(p);
    return s;
  }
  const std::size_t size = H5Tget_size(t.get());
  std::string buf(size, '\0');
  if (H5Aread(a.get(), t.get(), buf.data()) < 0) fail(node.file, obj, "cannot read attribute");
  const std::size_t end = buf.find_last_not_of('\0');
  buf.resize(end == std::string::npos ? 0 : end + 1);
  return buf;
}

}  // namespace cgcm::io::h5
