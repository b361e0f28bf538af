// HDF5 snapshots: bitwise round trip of a real DEM state (particles sorted by id,
// contacts with the normal/tangential split, gas fields), and clear errors for missing,
// foreign, truncated and malformed files; the overwrite rule; atomic writes.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>

#include "solver/io/error.hpp"
#include "solver/io/snapshot.hpp"
#include "tests/io/sample_system.hpp"
#include "tests/io/test_helpers.hpp"

namespace cgcm::io {
namespace {

namespace fs = std::filesystem;
using testing::bitwise_equal;

RunInfo run_a() { return {"run-A", "[domain]\nphi = 0.3\n", "abc123"}; }

Snapshot sample_snapshot(bool with_gas = true) {
  std::vector<dem::PairForce> pairs;
  const dem::System s = testing::sample_system(pairs);
  Snapshot snap = make_snapshot(s, pairs, run_a());
  if (with_gas) snap.gas = testing::sample_gas();
  return snap;
}

void expect_same(const Snapshot& a, const Snapshot& b) {
  EXPECT_EQ(a.run.run_id, b.run.run_id);
  EXPECT_EQ(a.run.scene_text, b.run.scene_text);
  EXPECT_EQ(a.run.scene_hash, b.run.scene_hash);
  EXPECT_EQ(b.cgcm_version, cgcm_version());
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.box_length.x, b.box_length.x);
  EXPECT_EQ(a.box_length.z, b.box_length.z);
  EXPECT_TRUE(bitwise_equal(a.id, b.id));
  EXPECT_TRUE(bitwise_equal(a.material, b.material));
  EXPECT_TRUE(bitwise_equal(a.radius, b.radius));
  EXPECT_TRUE(bitwise_equal(a.mass, b.mass));
  EXPECT_TRUE(bitwise_equal(a.position, b.position));
  EXPECT_TRUE(bitwise_equal(a.velocity, b.velocity));
  EXPECT_TRUE(bitwise_equal(a.angular_velocity, b.angular_velocity));
  EXPECT_TRUE(bitwise_equal(a.force, b.force));
  EXPECT_TRUE(bitwise_equal(a.contacts.id_i, b.contacts.id_i));
  EXPECT_TRUE(bitwise_equal(a.contacts.id_j, b.contacts.id_j));
  EXPECT_TRUE(bitwise_equal(a.contacts.branch, b.contacts.branch));
  EXPECT_TRUE(bitwise_equal(a.contacts.force_normal, b.contacts.force_normal));
  EXPECT_TRUE(bitwise_equal(a.contacts.force_tangential, b.contacts.force_tangential));
  EXPECT_TRUE(bitwise_equal(a.contacts.overlap, b.contacts.overlap));
  EXPECT_TRUE(bitwise_equal(a.contacts.in_contact, b.contacts.in_contact));
  ASSERT_EQ(a.gas.has_value(), b.gas.has_value());
  if (a.gas) {
    EXPECT_EQ(a.gas->grid.n, b.gas->grid.n);
    EXPECT_EQ(a.gas->grid.origin, b.gas->grid.origin);
    EXPECT_EQ(a.gas->grid.spacing, b.gas->grid.spacing);
    ASSERT_EQ(a.gas->fields.size(), b.gas->fields.size());
    for (std::size_t k = 0; k < a.gas->fields.size(); ++k) {
      EXPECT_EQ(a.gas->fields[k].name, b.gas->fields[k].name);
      EXPECT_EQ(a.gas->fields[k].units, b.gas->fields[k].units);
      EXPECT_EQ(a.gas->fields[k].components, b.gas->fields[k].components);
      EXPECT_TRUE(bitwise_equal(a.gas->fields[k].values, b.gas->fields[k].values));
    }
  }
}

// Expect an IoError whose message contains every fragment.
template <class F>
void expect_io_error(F&& f, std::initializer_list<std::string> fragments) {
  try {
    f();
    ADD_FAILURE() << "no IoError thrown";
  } catch (const IoError& e) {
    const std::string what = e.what();
    std::cout << "  IoError: " << what << '\n';  // the message a user sees
    for (const std::string& frag : fragments) EXPECT_NE(what.find(frag), std::string::npos) << what;
  }
}

TEST(Snapshot, ContentsOfARealSystem) {
  std::vector<dem::PairForce> pairs;
  const dem::System s = testing::sample_system(pairs);
  const Snapshot snap = make_snapshot(s, pairs, run_a());
  const dem::Particles& p = s.particles();
  ASSERT_EQ(snap.n_particles(), p.n_owned);
  EXPECT_TRUE(std::is_sorted(snap.id.begin(), snap.id.end()));
  EXPECT_EQ(snap.step, 40u);
  EXPECT_EQ(snap.time, s.time());
  ASSERT_GT(snap.contacts.size(), 50u);  // a dense packing
  for (std::size_t k = 0; k < snap.n_particles(); ++k)
    for (int d = 0; d < 3; ++d) {
      EXPECT_GE(snap.position[k][d], 0.0);
      EXPECT_LT(snap.position[k][d], s.box().length[d]);
    }
  // normal + tangential = recorded total, normal along the branch, tangential across it
  for (std::size_t m = 0; m < pairs.size(); ++m) {
    const cgcm::Vec3 sum = snap.contacts.force_normal[m] + snap.contacts.force_tangential[m];
    const double f = cgcm::norm(pairs[m].f_ij);
    EXPECT_NEAR(cgcm::norm(sum - pairs[m].f_ij), 0.0, 1e-12 * f);
    EXPECT_NEAR(cgcm::dot(snap.contacts.force_tangential[m], pairs[m].r_ij), 0.0,
                1e-9 * f * cgcm::norm(pairs[m].r_ij));
    EXPECT_EQ(snap.contacts.id_i[m], p.id[pairs[m].i]);
    EXPECT_EQ(snap.contacts.id_j[m], p.id[pairs[m].j]);
    EXPECT_EQ(snap.contacts.in_contact[m] == 1, snap.contacts.overlap[m] > 0.0);
  }
}

TEST(Snapshot, RoundTripIsBitwise) {
  const fs::path dir = testing::scratch_dir();
  const Snapshot snap = sample_snapshot();
  const fs::path file = snapshot_path(dir, snap.step);
  EXPECT_EQ(file.filename(), "snapshot_000000000040.h5");
  write_snapshot(file, snap);
  EXPECT_FALSE(fs::exists(fs::path(file.string() + ".tmp")));
  expect_same(snap, read_snapshot(file));
}

TEST(Snapshot, EmptyContactListAndNoGas) {
  const fs::path dir = testing::scratch_dir();
  Snapshot snap = sample_snapshot(false);
  snap.contacts = {};
  snap.run.scene_text = "";  // empty strings survive too
  write_snapshot(dir / "s.h5", snap);
  const Snapshot back = read_snapshot(dir / "s.h5");
  EXPECT_EQ(back.contacts.size(), 0u);
  EXPECT_EQ(back.run.scene_text, "");
  expect_same(snap, back);
}

TEST(Snapshot, LargeAndUnicodeSceneText) {
  const fs::path dir = testing::scratch_dir();
  Snapshot snap = sample_snapshot(false);
  std::string text = "# φ = 0.3, ρ_p = 1500 kg/m³, Y^R\n";
  while (text.size() < 300000) text += text;  // far beyond HDF5's 64 KiB compact attribute limit
  snap.run.scene_text = text;
  write_snapshot(dir / "s.h5", snap);
  EXPECT_EQ(read_snapshot(dir / "s.h5").run.scene_text, text);
}

TEST(Snapshot, MissingAndNonHdf5Files) {
  const fs::path dir = testing::scratch_dir();
  expect_io_error([&] { (void)read_snapshot(dir / "nope.h5"); }, {"nope.h5", "no such file"});
  std::ofstream(dir / "text.h5") << "this is not HDF5\n";
  expect_io_error([&] { (void)read_snapshot(dir / "text.h5"); }, {"text.h5", "not an HDF5 file"});
}

TEST(Snapshot, TruncatedFileGivesAClearError) {
  const fs::path dir = testing::scratch_dir();
  const fs::path file = dir / "s.h5";
  write_snapshot(file, sample_snapshot());
  const auto size = fs::file_size(file);
  for (const double frac : {0.9, 0.5, 0.1}) {
    const fs::path cut = dir / ("cut" + std::to_string(static_cast<int>(frac * 100)) + ".h5");
    fs::copy_file(file, cut);
    fs::resize_file(cut, static_cast<std::uintmax_t>(frac * static_cast<double>(size)));
    expect_io_error([&] { (void)read_snapshot(cut); }, {cut.filename().string()});
  }
  const fs::path tiny = dir / "tiny.h5";
  fs::copy_file(file, tiny);
  fs::resize_file(tiny, 100);  // inside the superblock
  expect_io_error([&] { (void)read_snapshot(tiny); }, {"tiny.h5"});
}

// Flipped bytes anywhere in the file: either an IoError naming the file, or (when the
// bytes are unused space) data identical to what was written; never a crash and never
// silently different data (metadata and data are checksummed).
TEST(Snapshot, CorruptBytesGiveAClearErrorNotWrongData) {
  const fs::path dir = testing::scratch_dir();
  const fs::path file = dir / "s.h5";
  const Snapshot snap = sample_snapshot();
  write_snapshot(file, snap);
  const auto size = static_cast<std::size_t>(fs::file_size(file));
  std::string bytes(size, '\0');
  std::ifstream(file, std::ios::binary).read(bytes.data(), static_cast<std::streamsize>(size));
  int detected = 0, tried = 0;
  for (std::size_t at = 0; at + 64 <= size; at += size / 97 + 1) {
    std::string bad = bytes;
    for (std::size_t k = 0; k < 64; ++k) bad[at + k] = static_cast<char>(bad[at + k] ^ 0x5a);
    const fs::path cut = dir / "corrupt.h5";
    std::ofstream(cut, std::ios::binary | std::ios::trunc) << bad;
    ++tried;
    try {
      const Snapshot back = read_snapshot(cut);
      SCOPED_TRACE("undetected flip of bytes " + std::to_string(at) + " .. " + std::to_string(at + 64));
      expect_same(snap, back);
    } catch (const IoError& e) {
      ++detected;
      EXPECT_NE(std::string(e.what()).find("corrupt.h5"), std::string::npos) << e.what();
    }
  }
  EXPECT_GT(detected, tried * 9 / 10);  // almost all of the file is checksummed
}

// Edit a written file through the raw HDF5 API.
template <class F>
void edit(const fs::path& file, F&& f) {
  const hid_t h = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(h, 0);
  f(h);
  H5Fclose(h);
}

TEST(Snapshot, MissingDatasetIsNamed) {
  const fs::path dir = testing::scratch_dir();
  const fs::path file = dir / "s.h5";
  write_snapshot(file, sample_snapshot());
  edit(file, [](hid_t h) { EXPECT_GE(H5Ldelete(h, "/contacts/overlap", H5P_DEFAULT), 0); });
  expect_io_error([&] { (void)read_snapshot(file); }, {"s.h5", "/contacts/overlap", "missing dataset"});
  edit(file, [](hid_t h) { EXPECT_GE(H5Ldelete(h, "/particles", H5P_DEFAULT), 0); });
  expect_io_error([&] { (void)read_snapshot(file); }, {"s.h5", "/particles", "missing group"});
}

TEST(Snapshot, WrongShapeAndDtypeAreNamed) {
  const fs::path dir = testing::scratch_dir();
  const fs::path file = dir / "s.h5";
  const Snapshot snap = sample_snapshot();
  write_snapshot(file, snap);
  const auto n = static_cast<hsize_t>(snap.n_particles());
  edit(file, [&](hid_t h) {  // velocity as (n, 2)
    H5Ldelete(h, "/particles/velocity", H5P_DEFAULT);
    const hsize_t dims[2] = {n, 2};
    const hid_t sp = H5Screate_simple(2, dims, nullptr);
    const hid_t ds = H5Dcreate2(h, "/particles/velocity", H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dclose(ds);
    H5Sclose(sp);
  });
  expect_io_error([&] { (void)read_snapshot(file); },
                  {"/particles/velocity", "shape (" + std::to_string(n) + ", 2)", "expected (" + std::to_string(n) + ", 3)"});
  write_snapshot(file, snap);
  edit(file, [&](hid_t h) {  // radius as float32
    H5Ldelete(h, "/particles/radius", H5P_DEFAULT);
    const hid_t sp = H5Screate_simple(1, &n, nullptr);
    const hid_t ds = H5Dcreate2(h, "/particles/radius", H5T_IEEE_F32LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dclose(ds);
    H5Sclose(sp);
  });
  expect_io_error([&] { (void)read_snapshot(file); }, {"/particles/radius", "dtype float32", "expected float64"});
}

TEST(Snapshot, InconsistentContentIsNamed) {
  const fs::path dir = testing::scratch_dir();
  const fs::path file = dir / "s.h5";
  const Snapshot snap = sample_snapshot(false);
  write_snapshot(file, snap);
  edit(file, [&](hid_t h) {  // every contact's id_i -> an id that no particle has
    const hid_t ds = H5Dopen2(h, "/contacts/id_i", H5P_DEFAULT);
    const std::vector<std::uint32_t> bad(snap.contacts.size(), 999999u);
    EXPECT_GE(H5Dwrite(ds, H5T_NATIVE_UINT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, bad.data()), 0);
    H5Dclose(ds);
  });
  expect_io_error([&] { (void)read_snapshot(file); }, {"s.h5", "/contacts/id_i", "particle id 999999"});
  Snapshot dup = snap;
  dup.id[1] = dup.id[0];
  EXPECT_THROW(write_snapshot(file, dup), std::invalid_argument);  // never written ...
  write_snapshot(file, snap);
  edit(file, [&](hid_t h) {  // ... but a file edited elsewhere is caught on reading
    const hid_t ds = H5Dopen2(h, "/particles/id", H5P_DEFAULT);
    EXPECT_GE(H5Dwrite(ds, H5T_NATIVE_UINT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, dup.id.data()), 0);
    H5Dclose(ds);
  });
  expect_io_error([&] { (void)read_snapshot(file); }, {"s.h5", "/particles/id", "not unique"});
}

TEST(Snapshot, ForeignHdf5FileIsRecognised) {
  const fs::path dir = testing::scratch_dir();
  const fs::path file = dir / "foreign.h5";
  const hid_t h = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(h, 0);
  H5Fclose(h);
  expect_io_error([&] { (void)read_snapshot(file); }, {"foreign.h5", "format", "not a cgcm-snapshot file"});
  // and a foreign file is not replaced without asking
  expect_io_error([&] { write_snapshot(file, sample_snapshot(false)); }, {"refusing to overwrite", "not a file of a cgcm run"});
  write_snapshot(file, sample_snapshot(false), {.overwrite_foreign = true});
  EXPECT_EQ(read_snapshot(file).run.run_id, "run-A");
}

TEST(Snapshot, AnotherRunsSnapshotIsNotOverwritten) {
  const fs::path dir = testing::scratch_dir();
  const fs::path file = dir / "s.h5";
  Snapshot snap = sample_snapshot(false);
  write_snapshot(file, snap);
  write_snapshot(file, snap);  // the same run may rewrite its own file (--resume)
  Snapshot other = snap;
  other.run.run_id = "run-B";
  other.time = 99.0;
  expect_io_error([&] { write_snapshot(file, other); }, {"s.h5", "refusing to overwrite", "run-A", "run-B"});
  EXPECT_EQ(read_snapshot(file).time, snap.time);  // untouched
  write_snapshot(file, other, {.overwrite_foreign = true});
  EXPECT_EQ(read_snapshot(file).time, 99.0);
}

TEST(Snapshot, FailedWriteLeavesThePreviousFileIntact) {
  const fs::path dir = testing::scratch_dir();
  const fs::path file = dir / "s.h5";
  const Snapshot good = sample_snapshot();
  write_snapshot(file, good);
  Snapshot bad = good;
  bad.time = 1.0;
  bad.gas->fields[0].name = "no_such_group/phi";  // HDF5 fails half-way through the file
  EXPECT_THROW(write_snapshot(file, bad), IoError);
  EXPECT_FALSE(fs::exists(fs::path(file.string() + ".tmp")));
  expect_same(good, read_snapshot(file));
  bad = good;
  bad.mass.pop_back();  // inconsistent sizes are refused before anything is written
  EXPECT_THROW(write_snapshot(file, bad), std::invalid_argument);
  expect_same(good, read_snapshot(file));
}

}  // namespace
}  // namespace cgcm::io
