#include "solver/io/hdf5_handles.hpp"

#include <algorithm>
#include <cstring>
#include <system_error>
#include <type_traits>

#include "solver/io/error.hpp"
#include "solver/io/hdf5_detail.hpp"

namespace cgcm::io::h5 {

namespace fs = std::filesystem;

namespace detail {

[[noreturn]] void fail(const fs::path& file, const std::string& object, const std::string& what) {
  const std::string h5 = last_error();
  throw IoError(file, object, h5.empty() ? what : what + " (HDF5: " + h5 + ")");
}

std::string describe_type(hid_t t) {
  const H5T_class_t c = H5Tget_class(t);
  const std::size_t bits = 8 * H5Tget_size(t);
  switch (c) {
    case H5T_INTEGER:
      return (H5Tget_sign(t) == H5T_SGN_NONE ? "uint" : "int") + std::to_string(bits);
    case H5T_FLOAT: return "float" + std::to_string(bits);
    case H5T_STRING: return "string";
    case H5T_COMPOUND: return "compound";
    default: return "type class " + std::to_string(static_cast<int>(c));
  }
}

}  // namespace detail

using detail::describe_type, detail::fail, detail::Traits;

namespace {

// HDF5 1.10.8 leaks internal free-list blocks when it rejects a damaged object header;
// the library's own clean-up at exit then gives up after 100 rounds and prints "HDF5:
// infinite loop closing library" and a line of package codes after cgcm's error message.
// Every file is closed explicitly (close_file, RAII handles), so that clean-up has nothing
// left to flush: skip it. Must run before the first HDF5 call, hence at static
// initialisation; it does not initialise the library. It also lets create_file write to disk
// directly: a file whose writes failed (a full disk, a file-size limit) cannot be closed,
// and the clean-up's attempt to close it crashed the process (H5F__close_cb, 1.10.8); it
// is left to the exit instead.
const bool no_atexit_cleanup = H5dont_atexit() >= 0;

// HDF5 keeps the blocks it frees in free lists of its own, without limit by default (~0.8 MB
// held at the end of a 37 k particle run): at most 256 KiB per kind of list, 1 MiB in all,
// are kept, the rest goes back to the allocator. Called before the first file is opened.
void limit_free_lists() {
  static const bool done = H5set_free_list_limits(1 << 20, 1 << 18, 1 << 20, 1 << 18, 1 << 20, 1 << 18) >= 0;
  (void)done;
}

std::string shape_text(const std::vector<hsize_t>& d) {
  std::string s = "(";
  for (std::size_t k = 0; k < d.size(); ++k) s += (k ? ", " : "") + std::to_string(d[k]);
  return s + (d.size() == 1 ? ",)" : ")");
}
std::string shape_text(const std::vector<long long>& d) {
  std::string s = "(";
  for (std::size_t k = 0; k < d.size(); ++k) s += (k ? ", " : "") + (d[k] < 0 ? std::string("any") : std::to_string(d[k]));
  return s + (d.size() == 1 ? ",)" : ")");
}

Node make_node(hid_t id, herr_t (*close)(hid_t), const fs::path& file, std::string path,
               const Shared* shared = nullptr) {
  return Node{Handle(id, close), file, std::move(path), shared};
}

hid_t transfer_of(const Node& n) noexcept { return n.shared ? n.shared->transfer() : H5P_DEFAULT; }

// The outcome of a data transfer: with other processes sharing the file, every one learns
// whether all succeeded, and each throws when one did not.
void settle(const Node& n, const std::string& obj, bool ok, const std::string& what) {
  if (n.shared && !n.shared->all(ok) && ok) throw FailedElsewhere(n.file, obj, what + ": failed on another process");
  if (!ok) fail(n.file, obj, what);
}

// A dataspace of `dims` with `part` selected (all of it when part is null or whole).
Handle file_space(const fs::path& file, const std::string& obj, const std::vector<hsize_t>& dims, const Part* part) {
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  if (!space.valid()) fail(file, obj, "cannot create dataspace");
  if (part == nullptr || part->whole) return space;
  if (part->dims != dims) throw IoError(file, obj, "a part of shape " + shape_text(part->dims) + " of a dataset of shape " + shape_text(dims));
  if (H5Sselect_none(space.get()) < 0) fail(file, obj, "cannot select");
  for (const Part::Slab& s : part->slabs) {
    const auto has_zero = std::find(s.count.begin(), s.count.end(), hsize_t{0}) != s.count.end() ||
                          std::find(s.block.begin(), s.block.end(), hsize_t{0}) != s.block.end();
    if (has_zero) continue;
    if (H5Sselect_hyperslab(space.get(), H5S_SELECT_OR, s.start.data(), s.stride.data(), s.count.data(),
                            s.block.data()) < 0)
      fail(file, obj, "cannot select a hyperslab");
  }
  return space;
}

// The memory side of a transfer of n values (a process may hold none of a shared dataset).
Handle memory_space(const fs::path& file, const std::string& obj, hsize_t n) {
  const hsize_t extent = std::max<hsize_t>(n, 1);
  Handle space(H5Screate_simple(1, &extent, nullptr), H5Sclose);
  if (!space.valid() || (n == 0 && H5Sselect_none(space.get()) < 0)) fail(file, obj, "cannot create dataspace");
  return space;
}

struct WalkState {
  std::string innermost;
};
herr_t walk_cb(unsigned n, const H5E_error2_t* err, void* data) {
  auto* st = static_cast<WalkState*>(data);
  if (n == 0 && err != nullptr && err->desc != nullptr) st->innermost = err->desc;
  return 0;
}

}  // namespace

QuietErrors::QuietErrors() noexcept {
  H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}
QuietErrors::~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

std::string last_error() {
  WalkState st;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, walk_cb, &st);
  return st.innermost;
}

Part Part::all(std::vector<hsize_t> dims) {
  Part p;
  p.dims = std::move(dims);
  p.whole = true;
  return p;
}

Part Part::rows(std::vector<hsize_t> dims, hsize_t first, hsize_t n) {
  Part p;
  p.dims = std::move(dims);
  if (n == 0) return p;
  Slab s;
  s.start.assign(p.dims.size(), 0);
  s.stride.assign(p.dims.size(), 1);
  s.block.assign(p.dims.size(), 1);
  s.count = p.dims;
  s.start[0] = first;
  s.count[0] = n;
  p.slabs.push_back(std::move(s));
  return p;
}

hsize_t Part::size() const {
  if (whole) {
    hsize_t n = 1;
    for (const hsize_t d : dims) n *= d;
    return n;
  }
  hsize_t n = 0;
  for (const Slab& s : slabs) {
    hsize_t m = 1;
    for (std::size_t k = 0; k < s.count.size(); ++k) m *= s.count[k] * s.block[k];
    n += m;
  }
  return n;
}

Rows Rows::share(hsize_t total, int index, int blocks) noexcept {
  const auto b = static_cast<hsize_t>(blocks), i = static_cast<hsize_t>(index);
  const hsize_t first = total / b * i + std::min(i, total % b);
  const hsize_t count = total / b + (i < total % b ? 1 : 0);
  return {first, count, total};
}

Part Rows::part(const std::vector<hsize_t>& rest) const {
  std::vector<hsize_t> dims{total};
  dims.insert(dims.end(), rest.begin(), rest.end());
  if (first == 0 && count == total) return Part::all(std::move(dims));
  return Part::rows(std::move(dims), first, count);
}

Handle file_access(const fs::path& file) {
  limit_free_lists();
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  // strong close: closing the file closes every object still open in it
  if (!fapl.valid() || H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG) < 0) fail(file, "", "cannot set up file access");
  // HDF5 1.10 object format (superblock v3, v2 object headers, v2 B-trees, fractal heaps,
  // chunk indexes): every piece of metadata carries a Jenkins lookup3 checksum, so a
  // damaged attribute, dataspace, datatype or chunk address is an error, never parsed.
  // The library's default (earliest) format has no metadata checksums at all. Readable
  // by HDF5 >= 1.10 (Debian 12 ships 1.10.8).
  if (H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V110, H5F_LIBVER_V110) < 0) fail(file, "", "cannot set up file access");
  return fapl;
}

Node create_file(const fs::path& file) {
  Handle fapl = file_access(file);
  // Written to disk as it is built (the default sec2 driver): a write that fails is an
  // error here and, with no_atexit_cleanup, no crash at exit. Without it, the file is built in
  // memory (the core driver) and written by the flush in close_file, which fails cleanly but
  // holds a copy of the whole file in memory meanwhile: at the end of a run, a checkpoint's
  // image was the run's peak memory (~9 MB of a 31 k particle packing's 65 MB). (An image
  // taken with H5Fget_file_image and written by hand would do too, but 1.10.8 gives the
  // 1.10-format image a wrong superblock checksum.)
  if (!no_atexit_cleanup && H5Pset_fapl_core(fapl.get(), std::size_t{1} << 20, /*backing_store=*/1) < 0)
    fail(file, "", "cannot set up file access");
  return create_file(file, fapl);
}

Node create_file(const fs::path& file, const Handle& fapl) {
  const hid_t f = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get());
  if (f < 0) fail(file, "", "cannot create HDF5 file");
  return make_node(f, H5Fclose, file, "/");
}

Node open_file(const fs::path& file, hid_t fapl) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw IoError(file, "", "no such file");
  if (!fs::is_regular_file(file, ec)) throw IoError(file, "", "not a regular file");
  const htri_t is = H5Fis_hdf5(file.c_str());
  if (is == 0) throw IoError(file, "", "not an HDF5 file (no HDF5 signature)");
  if (is < 0) fail(file, "", "cannot be read as HDF5 (truncated or corrupt?)");
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, fapl);
  if (f < 0) fail(file, "", "cannot open HDF5 file: truncated or corrupt");
  return make_node(f, H5Fclose, file, "/");
}

void close_file(Node& file) {
  if (!file.handle.valid()) return;
  if (H5Fflush(file.id(), H5F_SCOPE_LOCAL) < 0) fail(file.file, "", "cannot flush HDF5 file");
  if (H5Fclose(file.handle.release()) < 0) fail(file.file, "", "cannot close HDF5 file");
}

Node create_group(const Node& parent, std::string_view name) {
  const std::string n(name);
  const hid_t g = H5Gcreate2(parent.id(), n.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) fail(parent.file, parent.child(name), "cannot create group");
  return make_node(g, H5Gclose, parent.file, parent.child(name), parent.shared);
}

bool has_link(const Node& parent, std::string_view name) {
  const std::string n(name);
  const htri_t e = H5Lexists(parent.id(), n.c_str(), H5P_DEFAULT);
  if (e < 0) fail(parent.file, parent.child(name), "cannot look up link (corrupt file?)");
  return e > 0;
}

Node open_group(const Node& parent, std::string_view name) {
  const std::string n(name);
  if (!has_link(parent, name)) throw IoError(parent.file, parent.child(name), "missing group");
  const hid_t g = H5Gopen2(parent.id(), n.c_str(), H5P_DEFAULT);
  if (g < 0) fail(parent.file, parent.child(name), "cannot open group (corrupt file?)");
  return make_node(g, H5Gclose, parent.file, parent.child(name), parent.shared);
}

std::vector<std::string> link_names(const Node& group, std::string_view what) {
  const std::string fail_text = "cannot list " + std::string(what) + ": ";
  H5G_info_t info{};
  if (H5Gget_info(group.id(), &info) < 0) throw IoError(group.file, group.path, fail_text + last_error());
  std::vector<std::string> names;
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    const ssize_t len = H5Lget_name_by_idx(group.id(), ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
    if (len < 0) throw IoError(group.file, group.path, fail_text + last_error());
    std::string name(static_cast<std::size_t>(len) + 1, '\0');
    H5Lget_name_by_idx(group.id(), ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), name.size(), H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(len));
    names.push_back(std::move(name));
  }
  return names;
}

Node open_dataset(const Node& parent, std::string_view name) {
  const std::string n(name);
  Node d{Handle(H5Dopen2(parent.id(), n.c_str(), H5P_DEFAULT), H5Dclose), parent.file, parent.child(name),
         parent.shared};
  if (!d.handle.valid()) throw IoError(parent.file, d.path, "cannot open dataset (corrupt file?): " + last_error());
  return d;
}

namespace {

template <class T>
void write_dataset_impl(const Node& parent, std::string_view name, std::span<const T> data,
                        const std::vector<hsize_t>& dims, const Part* part, std::string_view units) {
  const std::string obj = parent.child(name);
  hsize_t count = 1;
  for (const hsize_t d : dims) count *= d;
  const hsize_t mine = part ? part->size() : count;
  if (mine != data.size())
    throw IoError(parent.file, obj, std::to_string(data.size()) + " values do not fill " +
                                        (part && !part->whole ? "this process's part of " : "") + "shape " + shape_text(dims));
  Handle space = file_space(parent.file, obj, dims, part);
  const std::string n(name);
  // Chunked with a Fletcher-32 checksum on the data (a flipped bit in a checkpoint is an
  // error, not a silently different restart); chunks of at most 256 KiB: the filter
  // pipeline holds ~3 copies of a chunk while it writes one, which with 1 MiB chunks was
  // 2.6 MB of a 37 k particle run's peak memory, at the end, writing the checkpoint. Empty datasets
  // (no contacts) stay contiguous: a chunk cannot be larger than a fixed extent. The
  // chunks follow from the whole shape only, so a file written in parts is laid out alike.
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  if (!dcpl.valid()) fail(parent.file, obj, "cannot create dataset properties");
  if (count > 0) {
    std::vector<hsize_t> chunk = dims;
    hsize_t row = 1;
    for (std::size_t k = 1; k < dims.size(); ++k) row *= dims[k];
    const hsize_t rows = std::max<hsize_t>(1, (hsize_t{1} << 18) / (sizeof(T) * row));
    if (!chunk.empty()) chunk[0] = std::min(dims[0], rows);
    if (!chunk.empty() && (H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()) < 0 ||
                           H5Pset_fletcher32(dcpl.get()) < 0))
      fail(parent.file, obj, "cannot set chunking/checksum");
  }
  Handle ds(H5Dcreate2(parent.id(), n.c_str(), Traits<T>::file(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
            H5Dclose);
  if (!ds.valid()) fail(parent.file, obj, "cannot create dataset");
  // Every process sharing the file takes part in the (collective) write, with or without values.
  if (count > 0) {
    const bool all = part == nullptr || part->whole;
    Handle mem = all ? Handle() : memory_space(parent.file, obj, mine);
    settle(parent, obj,
           H5Dwrite(ds.get(), Traits<T>::mem(), all ? H5S_ALL : mem.get(), all ? H5S_ALL : space.get(),
                    transfer_of(parent), data.data()) >= 0,
           "cannot write dataset");
  }
  if (!units.empty()) {
    Node dn{std::move(ds), parent.file, obj, parent.shared};
    write_attr(dn, "units", units);
  }
}

}  // namespace

template <class T>
void write_dataset(const Node& parent, std::string_view name, std::span<const T> data, const std::vector<hsize_t>& dims,
                   std::string_view units) {
  write_dataset_impl(parent, name, data, dims, nullptr, units);
}

template <class T>
void write_dataset(const Node& parent, std::string_view name, std::span<const T> data, const Part& part,
                   std::string_view units) {
  write_dataset_impl(parent, name, data, part.dims, &part, units);
}

template <class T>
std::vector<T> read_dataset(const Node& parent, std::string_view name, const std::vector<long long>& expected_dims,
                            std::vector<hsize_t>* dims_out, const Part* part) {
  const std::string obj = parent.child(name);
  const std::string n(name);
  if (!has_link(parent, name)) throw IoError(parent.file, obj, "missing dataset");
  Handle ds(H5Dopen2(parent.id(), n.c_str(), H5P_DEFAULT), H5Dclose);
  if (!ds.valid()) fail(parent.file, obj, "cannot open dataset (corrupt file?)");
  Handle type(H5Dget_type(ds.get()), H5Tclose);
  Handle space(H5Dget_space(ds.get()), H5Sclose);
  if (!type.valid() || !space.valid()) fail(parent.file, obj, "cannot inspect dataset");
  const bool sign_ok = Traits<T>::cls != H5T_INTEGER ||
                       (H5Tget_sign(type.get()) == H5T_SGN_NONE) == !Traits<T>::is_signed;
  if (H5Tget_class(type.get()) != Traits<T>::cls || H5Tget_size(type.get()) != sizeof(T) || !sign_ok)
    throw IoError(parent.file, obj, "dtype " + describe_type(type.get()) + ", expected " + Traits<T>::name);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) fail(parent.file, obj, "cannot read dataspace");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0 && H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) < 0)
    fail(parent.file, obj, "cannot read dataspace");
  bool ok = dims.size() == expected_dims.size();
  for (std::size_t k = 0; ok && k < dims.size(); ++k)
    ok = expected_dims[k] < 0 || dims[k] == static_cast<hsize_t>(expected_dims[k]);
  if (!ok) throw IoError(parent.file, obj, "shape " + shape_text(dims) + ", expected " + shape_text(expected_dims));
  hsize_t count = 1;
  for (const hsize_t d : dims) count *= d;
  const bool all = part == nullptr || part->whole;
  if (!all && part->dims != dims)
    throw IoError(parent.file, obj, "shape " + shape_text(dims) + ", a part of shape " + shape_text(part->dims) + " asked for");
  std::vector<T> out(all ? count : part->size());
  if (count > 0) {
    // every process sharing the file takes part in the (collective) read, with or without values
    Handle selected = all ? Handle() : file_space(parent.file, obj, dims, part);
    Handle mem = all ? Handle() : memory_space(parent.file, obj, out.size());
    settle(parent, obj,
           H5Dread(ds.get(), Traits<T>::mem(), all ? H5S_ALL : mem.get(), all ? H5S_ALL : selected.get(),
                   transfer_of(parent), out.data()) >= 0,
           "cannot read dataset data (truncated or corrupt file?)");
  }
  if (dims_out) *dims_out = dims;
  return out;
}

template void write_dataset<double>(const Node&, std::string_view, std::span<const double>, const Part&, std::string_view);
template void write_dataset<std::uint32_t>(const Node&, std::string_view, std::span<const std::uint32_t>, const Part&, std::string_view);
template void write_dataset<std::uint64_t>(const Node&, std::string_view, std::span<const std::uint64_t>, const Part&, std::string_view);
template void write_dataset<std::uint8_t>(const Node&, std::string_view, std::span<const std::uint8_t>, const Part&, std::string_view);
template void write_dataset<double>(const Node&, std::string_view, std::span<const double>, const std::vector<hsize_t>&, std::string_view);
template void write_dataset<std::uint32_t>(const Node&, std::string_view, std::span<const std::uint32_t>, const std::vector<hsize_t>&, std::string_view);
template void write_dataset<std::uint64_t>(const Node&, std::string_view, std::span<const std::uint64_t>, const std::vector<hsize_t>&, std::string_view);
template void write_dataset<std::uint8_t>(const Node&, std::string_view, std::span<const std::uint8_t>, const std::vector<hsize_t>&, std::string_view);
template std::vector<double> read_dataset<double>(const Node&, std::string_view, const std::vector<long long>&, std::vector<hsize_t>*, const Part*);
template std::vector<std::uint32_t> read_dataset<std::uint32_t>(const Node&, std::string_view, const std::vector<long long>&, std::vector<hsize_t>*, const Part*);
template std::vector<std::uint64_t> read_dataset<std::uint64_t>(const Node&, std::string_view, const std::vector<long long>&, std::vector<hsize_t>*, const Part*);
template std::vector<std::uint8_t> read_dataset<std::uint8_t>(const Node&, std::string_view, const std::vector<long long>&, std::vector<hsize_t>*, const Part*);

std::vector<hsize_t> dataset_shape(const Node& parent, std::string_view name) {
  const std::string obj = parent.child(name);
  const std::string n(name);
  if (!has_link(parent, name)) throw IoError(parent.file, obj, "missing dataset");
  Handle ds(H5Dopen2(parent.id(), n.c_str(), H5P_DEFAULT), H5Dclose);
  if (!ds.valid()) fail(parent.file, obj, "cannot open dataset (corrupt file?)");
  Handle space(H5Dget_space(ds.get()), H5Sclose);
  const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
  if (rank < 0) fail(parent.file, obj, "cannot read dataspace");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0 && H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) < 0)
    fail(parent.file, obj, "cannot read dataspace");
  return dims;
}

namespace {
// The (N, 3) doubles of a Vec3 array, handed to HDF5 in place (it copies bytes, the layout is
// three packed doubles): a copy of the array at every write was ~1.4 MB of a 31 k particle
// checkpoint's peak memory.
static_assert(sizeof(cgcm::Vec3) == 3 * sizeof(double) && std::is_standard_layout_v<cgcm::Vec3>);
std::span<const double> flat(std::span<const cgcm::Vec3> data) {
  return {reinterpret_cast<const double*>(data.data()), 3 * data.size()};
}
std::vector<cgcm::Vec3> unflatten(const std::vector<double>& flat) {
  std::vector<cgcm::Vec3> out(flat.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
  return out;
}
}  // namespace

void write_vec3(const Node& parent, std::string_view name, std::span<const cgcm::Vec3> data, std::string_view units) {
  write_dataset<double>(parent, name, flat(data), {data.size(), 3}, units);
}

void write_vec3(const Node& parent, std::string_view name, std::span<const cgcm::Vec3> data, std::string_view units,
                const Rows& rows) {
  write_dataset<double>(parent, name, flat(data), rows.part({3}), units);
}

std::vector<cgcm::Vec3> read_vec3(const Node& parent, std::string_view name, long long n) {
  return unflatten(read_dataset<double>(parent, name, {n, 3}));
}

std::vector<cgcm::Vec3> read_vec3(const Node& parent, std::string_view name, const Rows& rows) {
  const Part part = rows.part({3});
  return unflatten(read_dataset<double>(parent, name, {static_cast<long long>(rows.total), 3}, nullptr, &part));
}

}  // namespace cgcm::io::h5
