// Damaged HDF5 snapshots and checkpoints. Each file is truncated at many lengths and has
// single bytes (XOR 0xff) and single bits flipped at a systematic sample of offsets over
// the whole file, at every byte of the superblock, inside every stored chunk of every
// dataset and inside every located attribute value. Each read must either throw an
// IoError naming the damaged file or return exactly what was written (the byte was
// unused space); a crash, another exception type, a leaked HDF5 id or a read that returns
// different data fails the test. The last is the one that matters: a silently wrong
// snapshot biases the analysis, a silently wrong checkpoint a "bit-exact" restart.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <numeric>
#include <string>
#include <vector>

#include "solver/io/checkpoint.hpp"
#include "solver/io/error.hpp"
#include "solver/io/snapshot.hpp"
#include "tests/io/sample_system.hpp"
#include "tests/io/test_helpers.hpp"

namespace cgcm::io {
namespace {

namespace fs = std::filesystem;
using testing::bitwise_equal;

std::string load(const fs::path& f) {
  std::string bytes(static_cast<std::size_t>(fs::file_size(f)), '\0');
  std::ifstream(f, std::ios::binary).read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return bytes;
}

void store(const fs::path& f, const std::string& bytes) {
  std::ofstream out(f, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + f.string());
}

// A scene text of realistic size (the real scenes are 1-3 KB) with non-ASCII bytes.
std::string scene_text() {
  std::string s = "# granular gas, φ = 0.3, ρ_p = 1500 kg/m³\n[domain]\nbox = [20, 20, 20]\n";
  for (int k = 0; s.size() < 2500; ++k) s += "key_" + std::to_string(k) + " = " + std::to_string(0.125 * k) + "\n";
  return s;
}

RunInfo run_info() { return {"run-20240101T000000-abcdef", scene_text(), "fnv1a64:0123456789abcdef"}; }

// ---------------------------------------------------------------- the two file kinds

Snapshot sample_snapshot() {
  std::vector<dem::PairForce> pairs;
  const dem::System s = testing::sample_system(pairs);
  Snapshot snap = make_snapshot(s, pairs, run_info());
  snap.gas = testing::sample_gas();
  return snap;
}

bool same(const GasFields& a, const GasFields& b) {
  if (a.grid.n != b.grid.n || a.grid.origin != b.grid.origin || a.grid.spacing != b.grid.spacing) return false;
  if (a.fields.size() != b.fields.size()) return false;
  for (std::size_t k = 0; k < a.fields.size(); ++k) {
    const CellField &f = a.fields[k], &g = b.fields[k];
    if (f.name != g.name || f.units != g.units || f.components != g.components || !bitwise_equal(f.values, g.values))
      return false;
  }
  return true;
}

bool same_run(const RunInfo& a, const RunInfo& b) {
  return a.run_id == b.run_id && a.scene_text == b.scene_text && a.scene_hash == b.scene_hash;
}

bool bits_equal(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool bits_equal(const cgcm::Vec3& a, const cgcm::Vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same(const Snapshot& a, const Snapshot& b) {
  const ContactList &c = a.contacts, &d = b.contacts;
  return same_run(a.run, b.run) && a.cgcm_version == b.cgcm_version && bits_equal(a.time, b.time) &&
         bits_equal(a.dt, b.dt) && a.step == b.step && bits_equal(a.box_length, b.box_length) &&
         bitwise_equal(a.id, b.id) && bitwise_equal(a.material, b.material) && bitwise_equal(a.radius, b.radius) &&
         bitwise_equal(a.mass, b.mass) && bitwise_equal(a.position, b.position) &&
         bitwise_equal(a.velocity, b.velocity) && bitwise_equal(a.angular_velocity, b.angular_velocity) &&
         bitwise_equal(a.force, b.force) && bitwise_equal(c.id_i, d.id_i) && bitwise_equal(c.id_j, d.id_j) &&
         bitwise_equal(c.branch, d.branch) && bitwise_equal(c.force_normal, d.force_normal) &&
         bitwise_equal(c.force_tangential, d.force_tangential) && bitwise_equal(c.overlap, d.overlap) &&
         bitwise_equal(c.in_contact, d.in_contact) && a.gas.has_value() == b.gas.has_value() &&
         (!a.gas || same(*a.gas, *b.gas));
}

Checkpoint sample_checkpoint() {
  std::vector<dem::PairForce> pairs;
  const dem::System s = testing::sample_system(pairs, 60);
  Checkpoint c = make_checkpoint(s, run_info());
  Checkpoint::Gas g;
  g.n_cells = 24;
  for (auto* v : {&g.u, &g.eps_face, &g.h_prev}) v->resize(3 * g.n_cells);
  for (auto* v : {&g.p, &g.eps_cell}) v->resize(g.n_cells);
  std::iota(g.u.begin(), g.u.end(), 0.5);
  std::iota(g.eps_face.begin(), g.eps_face.end(), 0.7);
  std::iota(g.h_prev.begin(), g.h_prev.end(), -30.25);
  std::iota(g.p.begin(), g.p.end(), 101.0);
  std::iota(g.eps_cell.begin(), g.eps_cell.end(), 0.6);
  g.rho_bar = 1.2;
  g.dt_prev = 1e-6;
  g.time = c.time;
  g.steps = c.step / 10;
  c.gas = g;
  return c;
}

bool same(const dem::Particles& p, const dem::Particles& q) {
  return p.n_owned == q.n_owned && bitwise_equal(p.x, q.x) && bitwise_equal(p.v, q.v) &&
         bitwise_equal(p.omega, q.omega) && bitwise_equal(p.force, q.force) && bitwise_equal(p.torque, q.torque) &&
         bitwise_equal(p.radius, q.radius) && bitwise_equal(p.mass, q.mass) && bitwise_equal(p.inv_mass, q.inv_mass) &&
         bitwise_equal(p.inv_inertia, q.inv_inertia) && bitwise_equal(p.id, q.id) &&
         bitwise_equal(p.material, q.material) && bitwise_equal(p.external_force, q.external_force);
}

bool same(const Checkpoint& a, const Checkpoint& b) {
  if (a.gas.has_value() != b.gas.has_value()) return false;
  if (a.gas) {
    const Checkpoint::Gas &g = *a.gas, &h = *b.gas;
    if (g.n_cells != h.n_cells || !bitwise_equal(g.u, h.u) || !bitwise_equal(g.eps_face, h.eps_face) ||
        !bitwise_equal(g.h_prev, h.h_prev) || !bitwise_equal(g.p, h.p) || !bitwise_equal(g.eps_cell, h.eps_cell) ||
        !bits_equal(g.rho_bar, h.rho_bar) || !bits_equal(g.dt_prev, h.dt_prev) || !bits_equal(g.time, h.time) ||
        g.steps != h.steps)
      return false;
  }
  return same_run(a.run, b.run) && a.cgcm_version == b.cgcm_version && bits_equal(a.time, b.time) &&
         bits_equal(a.dt, b.dt) && bits_equal(a.skin, b.skin) && a.step == b.step && a.rebuilds == b.rebuilds &&
         bits_equal(a.box_length, b.box_length) && same(a.particles, b.particles) &&
         bitwise_equal(a.ghost_owner, b.ghost_owner) && bitwise_equal(a.ghost_shift, b.ghost_shift) &&
         bitwise_equal(a.nl_first, b.nl_first) && bitwise_equal(a.nl_partner, b.nl_partner) &&
         bitwise_equal(a.history_values, b.history_values) && bitwise_equal(a.history_active, b.history_active) &&
         bitwise_equal(a.history_id_a, b.history_id_a) && bitwise_equal(a.history_id_b, b.history_id_b) &&
         bitwise_equal(a.history_displacement, b.history_displacement) &&
         a.displacement_bound.has_value() == b.displacement_bound.has_value() &&
         (!a.displacement_bound || bits_equal(*a.displacement_bound, *b.displacement_bound));
}

// ---------------------------------------------------------------- where things are stored

// A byte range of the file and what it holds.
struct Region {
  std::string what;
  std::size_t begin = 0, size = 0;
};

struct Layout {
  std::vector<Region> chunks;            // every stored chunk of every dataset ("/particles/x chunk 0")
  std::vector<std::string> unprotected;  // datasets with stored raw data that is not Fletcher-32 checksummed
  std::vector<std::string> datasets;     // every dataset (for the report)
  std::vector<std::pair<std::string, std::string>> attributes;  // (object attribute, raw value bytes)
};

herr_t collect_attribute(hid_t loc, const char* name, const H5A_info_t*, void* data) {
  auto& out = *static_cast<std::pair<std::string, Layout*>*>(data);
  const hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  const hid_t t = H5Aget_type(a);
  std::string raw(H5Aget_storage_size(a), '\0');
  if (!raw.empty()) H5Aread(a, t, raw.data());  // the file type: the bytes as stored
  H5Tclose(t);
  H5Aclose(a);
  out.second->attributes.emplace_back(out.first + " attribute '" + name + "'", raw);
  return 0;
}

void collect_attributes(hid_t obj, const std::string& path, Layout& layout) {
  std::pair<std::string, Layout*> data{path, &layout};
  H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_attribute, &data);
}

herr_t collect_object(hid_t group, const char* name, const H5L_info_t*, void* data) {
  auto& layout = *static_cast<Layout*>(data);
  const std::string path = std::string("/") + name;
  const hid_t o = H5Oopen(group, name, H5P_DEFAULT);
  collect_attributes(o, path, layout);
  if (H5Iget_type(o) == H5I_DATASET) {
    layout.datasets.push_back(path);
    const hid_t dcpl = H5Dget_create_plist(o);
    const H5D_layout_t kind = H5Pget_layout(dcpl);
    unsigned flags = 0, config = 0;
    std::size_t n_values = 0;
    char filter_name[32];
    const bool fletcher = H5Pget_filter_by_id2(dcpl, H5Z_FILTER_FLETCHER32, &flags, &n_values, nullptr,
                                               sizeof filter_name, filter_name, &config) >= 0;
    if (kind == H5D_CHUNKED) {
      hsize_t n = 0;
      const hid_t space = H5Dget_space(o);
      H5Dget_num_chunks(o, space, &n);
      for (hsize_t k = 0; k < n; ++k) {
        std::vector<hsize_t> offset(8);
        unsigned mask = 0;
        haddr_t addr = 0;
        hsize_t size = 0;
        H5Dget_chunk_info(o, space, k, offset.data(), &mask, &addr, &size);
        layout.chunks.push_back({path + " chunk " + std::to_string(k), static_cast<std::size_t>(addr),
                                 static_cast<std::size_t>(size)});
      }
      H5Sclose(space);
      if (!fletcher && n > 0) layout.unprotected.push_back(path + " (chunked without Fletcher-32)");
    } else if (H5Dget_storage_size(o) > 0 && kind == H5D_CONTIGUOUS) {
      layout.unprotected.push_back(path + " (contiguous, " + std::to_string(H5Dget_storage_size(o)) + " bytes)");
    }
    H5Pclose(dcpl);
  }
  H5Oclose(o);
  return 0;
}

Layout file_layout(const fs::path& file) {
  Layout layout;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0);
  collect_attributes(f, "/", layout);
  H5Lvisit(f, H5_INDEX_NAME, H5_ITER_INC, collect_object, &layout);
  H5Fclose(f);
  return layout;
}

// Every place where `needle` occurs in `hay` (at most `cap`).
std::vector<std::size_t> occurrences(const std::string& hay, const std::string& needle, std::size_t cap = 8) {
  std::vector<std::size_t> at;
  for (std::size_t p = hay.find(needle); p != std::string::npos && at.size() < cap; p = hay.find(needle, p + 1))
    at.push_back(p);
  return at;
}

// ---------------------------------------------------------------- reading damaged copies

enum class Outcome { error, identical, wrong };

// One file kind: its clean bytes, what reading them gives, and a tally of damaged reads.
template <class T>
class Subject {
 public:
  Subject(std::string kind, const fs::path& dir, const fs::path& clean, std::function<T(const fs::path&)> read)
      : kind_(std::move(kind)), damaged_(dir / ("damaged_" + kind_ + ".h5")), read_(std::move(read)) {
    bytes_ = load(clean);
    expected_ = read_(clean);
  }
  [[nodiscard]] const std::string& bytes() const { return bytes_; }
  [[nodiscard]] const std::string& kind() const { return kind_; }

  // Read `bytes` from disk; any outcome other than a named IoError or the clean result is
  // a test failure, reported with `what`.
  Outcome read(const std::string& bytes, const std::string& what, std::size_t at = std::string::npos) {
    store(damaged_, bytes);
    ++tried_;
    Outcome o = Outcome::wrong;
    try {
      const T back = read_(damaged_);
      o = same(back, expected_) ? Outcome::identical : Outcome::wrong;
      if (o == Outcome::wrong) ADD_FAILURE() << kind_ << ": " << what << ": read returned different data, no error";
    } catch (const IoError& e) {
      o = Outcome::error;
      const std::string msg = e.what();
      if (e.file() != damaged_ || msg.find(damaged_.string()) == std::string::npos)
        ADD_FAILURE() << kind_ << ": " << what << ": the error does not name the file: " << msg;
      ++messages_[first_words(msg.substr(msg.find(".h5") + 3))];
    } catch (const std::exception& e) {
      ADD_FAILURE() << kind_ << ": " << what << ": " << typeid(e).name() << " instead of IoError: " << e.what();
    }
    // a failed read must close everything it opened (a leaked file id would also make
    // HDF5 reuse its cached metadata for the next copy)
    const ssize_t open = H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL);
    if (open != 0) ADD_FAILURE() << kind_ << ": " << what << ": " << open << " HDF5 ids left open";
    (o == Outcome::error ? errors_ : identical_) += o != Outcome::wrong;
    if (o == Outcome::identical && at != std::string::npos) identical_at_.push_back(at);
    return o;
  }

  Outcome flip(std::size_t at, unsigned char mask, const std::string& what) {
    std::string b = bytes_;
    b[at] = static_cast<char>(static_cast<unsigned char>(b[at]) ^ mask);
    char hex[64];
    std::snprintf(hex, sizeof hex, " (byte %zu ^ 0x%02x)", at, mask);
    return read(b, what + hex, at);
  }

  void report(const std::string& part) {
    std::cout << "[corruption] " << kind_ << " " << part << ": " << tried_ << " damaged reads, " << errors_
              << " IoError, " << identical_ << " identical (unused bytes), " << (tried_ - errors_ - identical_)
              << " wrong\n";
    for (const auto& [m, n] : messages_) std::cout << "    " << n << " x " << m << "\n";
    if (!identical_at_.empty()) {
      std::cout << "    unused bytes at";
      for (std::size_t k = 0; k < identical_at_.size() && k < 24; ++k) std::cout << " " << identical_at_[k];
      std::cout << (identical_at_.size() > 24 ? " ...\n" : "\n");
    }
    tried_ = errors_ = identical_ = 0;
    messages_.clear();
    identical_at_.clear();
  }

 private:
  static std::string first_words(const std::string& s) {
    // the object and the reason, without numbers that differ per offset
    std::string out;
    for (const char c : s.substr(0, 110)) out += (c >= '0' && c <= '9') ? '#' : c;
    return out;
  }
  std::string kind_;
  fs::path damaged_;
  std::function<T(const fs::path&)> read_;
  std::string bytes_;
  T expected_;
  int tried_ = 0, errors_ = 0, identical_ = 0;
  std::map<std::string, int> messages_;
  std::vector<std::size_t> identical_at_;
};

// ---------------------------------------------------------------- the checks

template <class T>
void truncations(Subject<T>& s) {
  const std::size_t size = s.bytes().size();
  std::vector<std::size_t> lengths;
  for (std::size_t k = 0; k < 64; ++k) lengths.push_back(size * k / 64);
  for (std::size_t k = 1; k <= 16; ++k) lengths.push_back(size - k);
  for (const std::size_t len : lengths) {
    const Outcome o = s.read(s.bytes().substr(0, len), "truncated to " + std::to_string(len) + " of " +
                                                        std::to_string(size) + " bytes");
    EXPECT_EQ(o, Outcome::error) << s.kind() << " truncated to " << len << " bytes was read without an error";
  }
  s.report("truncated at every 1/64 of its size and by 1..16 bytes");
}

// Every byte and every bit of the superblock (48 bytes in the 1.10 format), then every
// `stride`-th byte of the whole file XOR 0xff and the bytes half-way between with one
// bit flipped. Unused bytes may read back identical; nothing may read back different.
template <class T>
void sweep(Subject<T>& s, std::size_t samples) {
  const std::size_t size = s.bytes().size();
  for (std::size_t at = 0; at < 48; ++at)
    for (const unsigned mask : {0xffu, 1u, 2u, 4u, 8u, 16u, 32u, 64u, 128u}) {
      const Outcome o = s.flip(at, static_cast<unsigned char>(mask), "superblock");
      EXPECT_EQ(o, Outcome::error) << s.kind() << ": superblock byte " << at << " ^ " << mask << " not detected";
    }
  s.report("superblock, every byte and every bit");
  const std::size_t stride = std::max<std::size_t>(1, size / samples);
  for (std::size_t at = 0; at < size; at += stride) s.flip(at, 0xff, "sweep");
  for (std::size_t at = stride / 2, k = 0; at < size; at += stride, ++k)
    s.flip(at, static_cast<unsigned char>(1u << (k % 8)), "sweep");
  s.report("whole file, every " + std::to_string(stride) + "th byte ^ 0xff and one bit between");
}

// Inside every stored chunk (the data and the 4-byte Fletcher-32 checksum after it): its
// first and last 32 bytes and every 29th byte between, alternately XOR 0xff and one bit.
// Each must be caught. (Fletcher-32 over 16-bit words catches every change within one
// byte; the sample shows that the reader asks HDF5 to verify it.)
template <class T>
void every_dataset(Subject<T>& s, const Layout& layout) {
  std::map<std::string, std::pair<int, int>> per_dataset;  // flips, caught
  for (const Region& r : layout.chunks) {
    ASSERT_LE(r.begin + r.size, s.bytes().size()) << r.what;
    const std::string ds = r.what.substr(0, r.what.find(" chunk "));
    for (std::size_t k = 0; k < r.size; ++k) {
      if (k >= 32 && k + 32 < r.size && k % 29 != 0) continue;
      const Outcome o = s.flip(r.begin + k, k % 2 ? 0xff : static_cast<unsigned char>(1u << (k % 8)), r.what);
      auto& [flips, caught] = per_dataset[ds];
      ++flips;
      caught += o == Outcome::error;
      EXPECT_EQ(o, Outcome::error) << s.kind() << ": flip in " << r.what << " byte " << k << " not detected";
    }
  }
  int with_data = 0;
  for (const std::string& ds : layout.datasets) {
    const auto it = per_dataset.find(ds);
    if (it == per_dataset.end()) {
      std::cout << "    " << ds << ": no stored data (empty)\n";
      continue;
    }
    ++with_data;
    std::cout << "    " << ds << ": " << it->second.second << "/" << it->second.first << " flips caught\n";
  }
  EXPECT_GT(with_data, 10) << s.kind() << ": the sample should have data in most datasets";
  s.report("inside every dataset's chunks");
}

// Every byte of every attribute value found in the file (values of >= 4 bytes; shorter
// ones, e.g. units "m", cannot be told apart from other bytes and are left to the sweep);
// values longer than 64 bytes (the scene text) at every 23rd byte and their last 16.
template <class T>
void attribute_values(Subject<T>& s, const Layout& layout) {
  int located = 0, short_values = 0;
  for (const auto& [name, raw] : layout.attributes) {
    if (raw.size() < 4) {
      ++short_values;
      continue;
    }
    // a value can occur more than once (the same time in / and /gas): each copy
    // and a stale copy may lie in space HDF5 freed (a flip there changes nothing, which
    // Subject checks): the copy the reader uses is the one where every flip is an error
    const auto at = occurrences(s.bytes(), raw);
    EXPECT_FALSE(at.empty()) << s.kind() << ": value of " << name << " not found in the file";
    located += !at.empty();
    bool caught_in_one_copy = false;
    for (const std::size_t p : at) {
      bool all = true;
      for (std::size_t k = 0; k < raw.size(); ++k) {
        if (raw.size() > 64 && k % 23 != 0 && k + 16 < raw.size()) continue;
        all = s.flip(p + k, k % 2 ? 0xff : static_cast<unsigned char>(1u << (k % 8)), name) == Outcome::error && all;
      }
      caught_in_one_copy = caught_in_one_copy || all;
    }
    EXPECT_TRUE(at.empty() || caught_in_one_copy) << s.kind() << ": a flip in the value of " << name << " is not detected";
  }
  std::cout << "    " << located << " attribute values located (" << short_values
            << " shorter than 4 bytes left to the sweep)\n";
  s.report("inside every attribute value");
}

// The two file kinds, written once per test.
struct SnapshotFile {
  fs::path dir = testing::scratch_dir();
  fs::path clean = dir / "snapshot.h5";
  Subject<Snapshot> subject = make();
  Subject<Snapshot> make() {
    write_snapshot(clean, sample_snapshot());
    return {"snapshot", dir, clean, [](const fs::path& f) { return read_snapshot(f); }};
  }
};
struct CheckpointFile {
  fs::path dir = testing::scratch_dir();
  fs::path clean = dir / "checkpoint.h5";
  Subject<Checkpoint> subject = make();
  Subject<Checkpoint> make() {
    write_checkpoint(clean, sample_checkpoint());
    return {"checkpoint", dir, clean, [](const fs::path& f) { return read_checkpoint(f); }};
  }
};

TEST(Corruption, EveryStoredDatasetIsChunkedWithFletcher32) {
  for (const bool snapshot : {true, false}) {
    // one at a time: both write into this test's scratch directory
    const fs::path f = snapshot ? SnapshotFile().clean : CheckpointFile().clean;
    const Layout layout = file_layout(f);
    std::cout << "[corruption] " << f.filename().string() << ": " << fs::file_size(f) << " bytes, "
              << layout.datasets.size() << " datasets in " << layout.chunks.size() << " chunks, "
              << layout.attributes.size() << " attributes\n";
    EXPECT_GE(layout.datasets.size(), 17u);
    EXPECT_GE(layout.chunks.size(), 17u);
    for (const std::string& u : layout.unprotected) ADD_FAILURE() << f << ": data without a checksum: " << u;
  }
}

TEST(Corruption, TruncatedSnapshot) {
  SnapshotFile f;
  truncations(f.subject);
}
TEST(Corruption, TruncatedCheckpoint) {
  CheckpointFile f;
  truncations(f.subject);
}
TEST(Corruption, FlipsOverTheWholeSnapshot) {
  SnapshotFile f;
  sweep(f.subject, 1000);
}
TEST(Corruption, FlipsOverTheWholeCheckpoint) {
  CheckpointFile f;
  sweep(f.subject, 1000);
}
TEST(Corruption, FlipsInEverySnapshotDataset) {
  SnapshotFile f;
  every_dataset(f.subject, file_layout(f.clean));
}
TEST(Corruption, FlipsInEveryCheckpointDataset) {
  CheckpointFile f;
  every_dataset(f.subject, file_layout(f.clean));
}
TEST(Corruption, FlipsInSnapshotAttributes) {
  SnapshotFile f;
  attribute_values(f.subject, file_layout(f.clean));
}
TEST(Corruption, FlipsInCheckpointAttributes) {
  CheckpointFile f;
  attribute_values(f.subject, file_layout(f.clean));
}

// Scene texts past the fractal heap's 4 KiB managed-object limit and past the 64 KiB
// limit of an attribute message in an object header are stored differently by HDF5;
// their bytes must be checked as well.
TEST(Corruption, FlipsInALongSceneText) {
  const fs::path dir = testing::scratch_dir();
  for (const std::size_t length : {6000u, 100000u}) {
    Snapshot snap = sample_snapshot();
    std::string text = scene_text();
    while (text.size() < length) text += "# " + std::to_string(text.size()) + " padding comment\n";
    snap.run.scene_text = text;
    const fs::path clean = dir / ("scene" + std::to_string(length) + ".h5");
    write_snapshot(clean, snap);
    Subject<Snapshot> s("snapshot", dir, clean, [](const fs::path& f) { return read_snapshot(f); });
    const auto at = occurrences(s.bytes(), text);
    ASSERT_EQ(at.size(), 1u) << length << "-byte scene text not stored verbatim once";
    for (std::size_t k = 0; k < text.size(); k += text.size() / 97 + 1) {
      const Outcome o = s.flip(at[0] + k, 0x20, "scene text");
      EXPECT_EQ(o, Outcome::error) << length << "-byte scene text: flip at byte " << k << " not detected";
    }
    s.report("scene text of " + std::to_string(text.size()) + " bytes");
  }
}

}  // namespace
}  // namespace cgcm::io
