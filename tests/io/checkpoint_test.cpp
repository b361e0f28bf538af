// Checkpoints: every per-particle array in storage order, the ghost images, the neighbour
// list and the contact history survive write + read bit for bit; the id-keyed history
// agrees with ContactHistory::find; truncated / wrong-kind files give clear errors.
#include <gtest/gtest.h>

#include <fstream>

#include <filesystem>

#include "solver/io/checkpoint.hpp"
#include "solver/io/error.hpp"
#include "solver/io/hdf5_handles.hpp"
#include "solver/io/hdf5_layout.hpp"
#include "tests/io/sample_system.hpp"
#include "tests/io/test_helpers.hpp"

namespace cgcm::io {
namespace {

namespace fs = std::filesystem;
using testing::bitwise_equal;

TEST(Checkpoint, CapturesTheSystemState) {
  std::vector<dem::PairForce> pairs;
  const dem::System s = testing::sample_system(pairs, 60);
  const Checkpoint c = make_checkpoint(s, {"run-A", "scene", "h"});
  const dem::Particles& p = s.particles();
  EXPECT_EQ(c.particles.n_owned, p.n_owned);
  EXPECT_EQ(c.particles.size(), p.n_owned);  // ghosts are not copied as particles
  EXPECT_EQ(c.ghost_owner.size(), p.n_ghost());
  EXPECT_GT(p.n_ghost(), 0u);
  EXPECT_EQ(c.step, 60u);
  EXPECT_EQ(c.rebuilds, s.rebuilds());
  EXPECT_EQ(c.nl_partner.size(), s.neighbours().n_pairs());
  ASSERT_EQ(c.history_values.size(), c.nl_partner.size());
  // frictional contacts have a history, keyed (smaller id, larger id)
  ASSERT_GT(c.history_id_a.size(), 20u);
  ASSERT_EQ(c.history_active.size(), c.history_values.size());
  std::size_t flagged = 0;
  for (const auto a : c.history_active) flagged += a;
  EXPECT_EQ(c.history_id_a.size(), flagged);
  EXPECT_GE(flagged, s.history().n_active());  // n_active counts the non-zero values
  for (std::size_t k = 0; k < c.history_id_a.size(); ++k) {
    EXPECT_LT(c.history_id_a[k], c.history_id_b[k]);
    const cgcm::Vec3 h = s.history().find(p, s.neighbours(), c.history_id_a[k], c.history_id_b[k]);
    EXPECT_EQ(h.x, c.history_displacement[k].x);
    EXPECT_EQ(h.y, c.history_displacement[k].y);
    EXPECT_EQ(h.z, c.history_displacement[k].z);
  }
  // the rebuild trigger, needed for a bit-exact restart (System::displacement_bound)
  ASSERT_TRUE(c.displacement_bound.has_value());
  EXPECT_EQ(*c.displacement_bound, s.displacement_bound());
}

TEST(Checkpoint, RoundTripOfEveryArrayIsBitwise) {
  const fs::path dir = testing::scratch_dir();
  std::vector<dem::PairForce> pairs;
  const dem::System s = testing::sample_system(pairs, 60);
  Checkpoint c = make_checkpoint(s, {"run-A", "scene text\nwith lines", "h"});
  c.particles.external_force[3] = {1e-9, -2e-9, 3e-300};  // a non-trivial coupling force
  c.displacement_bound = 0.123456789e-6;                  // the optional attribute, when the DEM provides it
  const fs::path file = checkpoint_path(dir);
  write_checkpoint(file, c);
  const Checkpoint r = read_checkpoint(file);
  EXPECT_EQ(r.run.run_id, "run-A");
  EXPECT_EQ(r.run.scene_text, "scene text\nwith lines");
  EXPECT_EQ(r.cgcm_version, cgcm_version());
  EXPECT_EQ(r.time, c.time);
  EXPECT_EQ(r.dt, c.dt);
  EXPECT_EQ(r.skin, c.skin);
  EXPECT_EQ(r.step, c.step);
  EXPECT_EQ(r.rebuilds, c.rebuilds);
  EXPECT_EQ(r.box_length.y, c.box_length.y);
  const dem::Particles &a = c.particles, &b = r.particles;
  EXPECT_EQ(b.n_owned, a.n_owned);
  EXPECT_TRUE(bitwise_equal(a.x, b.x));
  EXPECT_TRUE(bitwise_equal(a.v, b.v));
  EXPECT_TRUE(bitwise_equal(a.omega, b.omega));
  EXPECT_TRUE(bitwise_equal(a.force, b.force));
  EXPECT_TRUE(bitwise_equal(a.torque, b.torque));
  EXPECT_TRUE(bitwise_equal(a.external_force, b.external_force));
  EXPECT_TRUE(bitwise_equal(a.radius, b.radius));
  EXPECT_TRUE(bitwise_equal(a.mass, b.mass));
  EXPECT_TRUE(bitwise_equal(a.inv_mass, b.inv_mass));
  EXPECT_TRUE(bitwise_equal(a.inv_inertia, b.inv_inertia));
  EXPECT_TRUE(bitwise_equal(a.id, b.id));
  EXPECT_TRUE(bitwise_equal(a.material, b.material));
  EXPECT_TRUE(bitwise_equal(c.ghost_owner, r.ghost_owner));
  EXPECT_TRUE(bitwise_equal(c.ghost_shift, r.ghost_shift));
  EXPECT_TRUE(bitwise_equal(c.nl_first, r.nl_first));
  EXPECT_TRUE(bitwise_equal(c.nl_partner, r.nl_partner));
  EXPECT_TRUE(bitwise_equal(c.history_values, r.history_values));
  EXPECT_TRUE(bitwise_equal(c.history_active, r.history_active));
  EXPECT_TRUE(bitwise_equal(c.history_id_a, r.history_id_a));
  EXPECT_TRUE(bitwise_equal(c.history_id_b, r.history_id_b));
  EXPECT_TRUE(bitwise_equal(c.history_displacement, r.history_displacement));
  ASSERT_TRUE(r.displacement_bound.has_value());
  EXPECT_EQ(*r.displacement_bound, *c.displacement_bound);
  // the restored particles are a valid start for a new System (same storage order)
  EXPECT_NO_THROW(dem::System(testing::sample_config(), r.particles));
}

TEST(Checkpoint, GhostEntriesAreRecreatedBitForBit) {
  const fs::path dir = testing::scratch_dir();
  std::vector<dem::PairForce> pairs;
  const dem::System s = testing::sample_system(pairs, 60);
  write_checkpoint(dir / "c.h5", make_checkpoint(s, {"run-A", "", ""}));
  const dem::Particles q = particles_with_ghosts(read_checkpoint(dir / "c.h5"));
  const dem::Particles& p = s.particles();
  ASSERT_EQ(q.size(), p.size());
  EXPECT_EQ(q.n_owned, p.n_owned);
  EXPECT_TRUE(bitwise_equal(q.x, p.x));  // ghost positions included
  // ghost v and omega are dead state at the end of a step in System (refreshed after the
  // drift of the next step, before any use; they still hold the mid-step values): compare
  // the owned entries, and the ghosts against their owners
  const auto owned = [&](const std::vector<cgcm::Vec3>& a) {
    return std::vector<cgcm::Vec3>(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(p.n_owned));
  };
  EXPECT_TRUE(bitwise_equal(owned(q.v), owned(p.v)));
  EXPECT_TRUE(bitwise_equal(owned(q.omega), owned(p.omega)));
  for (std::size_t g = 0; g < q.n_ghost(); ++g) {
    EXPECT_EQ(q.v[q.n_owned + g].x, p.v[p.ghost_owner[g]].x);
    EXPECT_EQ(q.omega[q.n_owned + g].z, p.omega[p.ghost_owner[g]].z);
  }
  EXPECT_TRUE(bitwise_equal(q.force, p.force));
  EXPECT_TRUE(bitwise_equal(q.torque, p.torque));
  EXPECT_TRUE(bitwise_equal(q.radius, p.radius));
  EXPECT_TRUE(bitwise_equal(q.mass, p.mass));
  EXPECT_TRUE(bitwise_equal(q.inv_mass, p.inv_mass));
  EXPECT_TRUE(bitwise_equal(q.inv_inertia, p.inv_inertia));
  EXPECT_TRUE(bitwise_equal(q.id, p.id));
  EXPECT_TRUE(bitwise_equal(q.material, p.material));
  EXPECT_TRUE(bitwise_equal(q.external_force, p.external_force));
  EXPECT_TRUE(bitwise_equal(q.ghost_owner, p.ghost_owner));
  EXPECT_TRUE(bitwise_equal(q.ghost_shift, p.ghost_shift));
}

// A run writes its checkpoint from views of the System's arrays (checkpoint_data): the
// file holds the same bytes as one written from a copy (make_checkpoint).
TEST(Checkpoint, WrittenFromTheSystemsArraysEqualsTheCopy) {
  const fs::path dir = testing::scratch_dir();
  std::vector<dem::PairForce> pairs;
  const dem::System s = testing::sample_system(pairs, 60);
  const RunInfo run{"run-A", "scene", "h"};
  write_checkpoint(dir / "copy.h5", make_checkpoint(s, run));
  write_checkpoint(dir / "view.h5", checkpoint_data(s, run));
  const auto bytes = [](const fs::path& f) {
    std::string data(static_cast<std::size_t>(fs::file_size(f)), '\0');
    std::ifstream(f, std::ios::binary).read(data.data(), static_cast<std::streamsize>(data.size()));
    return data;
  };
  std::string a = bytes(dir / "copy.h5"), b = bytes(dir / "view.h5");
  // HDF5 stamps each object with its creation time, to the second: two writes that straddle a
  // second differ there (it failed so once on a fresh machine). Written again, both fall in
  // one second; a real difference persists.
  if (a != b) {
    write_checkpoint(dir / "copy.h5", make_checkpoint(s, run));
    write_checkpoint(dir / "view.h5", checkpoint_data(s, run));
    a = bytes(dir / "copy.h5");
    b = bytes(dir / "view.h5");
  }
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "the two files differ (" << a.size() << " and " << b.size() << " bytes)";
}

// The history is stored once: a flag per list entry and the active contacts keyed by ids;
// the per-entry values are rebuilt from the keyed ones. Files of the earlier layout, which
// also held /contact_history/values, read to the same state.
TEST(Checkpoint, PerEntryHistoryComesFromTheKeyedOnesAndTheEarlierLayoutReads) {
  const fs::path dir = testing::scratch_dir();
  std::vector<dem::PairForce> pairs;
  const dem::System s = testing::sample_system(pairs, 60);
  const RunInfo run{"run-A", "scene", "h"};
  const CheckpointData d = checkpoint_data(s, run);
  ASSERT_GT(d.history_id_a.size(), 20u);
  const fs::path slim = dir / "slim.h5", earlier = dir / "earlier.h5";
  write_checkpoint(slim, d);
  {  // the earlier layout: the same file with the values per list entry
    h5::Node root = h5::create_file(earlier);
    layout::write_checkpoint_root(root, d);
    layout::write_checkpoint_particles(root, d, h5::Rows::all(d.n_owned));
    layout::write_pair_state(root, d, layout::PairStateRows::all(d));
    h5::Node g = h5::open_group(root, "contact_history");
    h5::write_vec3(g, "values", d.history_values, "m");
    h5::close_file(root);
  }
  {
    h5::QuietErrors quiet;
    h5::Node root = h5::open_file(slim);
    EXPECT_FALSE(h5::has_link(h5::open_group(root, "contact_history"), "values"));
  }
  EXPECT_LT(fs::file_size(slim) + 24 * d.history_values.size() / 2, fs::file_size(earlier));
  for (const fs::path& f : {slim, earlier}) {
    const Checkpoint r = read_checkpoint(f);
    EXPECT_TRUE(bitwise_equal(s.history().values, r.history_values)) << f;
    EXPECT_TRUE(bitwise_equal(s.history().active, r.history_active)) << f;
  }
}

TEST(Checkpoint, FrictionlessSystemHasNoHistory) {
  const fs::path dir = testing::scratch_dir();
  dem::SystemConfig cfg = testing::sample_config();
  cfg.effects.friction = false;
  dem::System s(cfg, testing::sample_particles());
  s.run(10);
  const Checkpoint c = make_checkpoint(s, {"run-A", "", ""});
  EXPECT_TRUE(c.history_id_a.empty());
  write_checkpoint(dir / "c.h5", c);
  const Checkpoint r = read_checkpoint(dir / "c.h5");
  EXPECT_TRUE(bitwise_equal(c.history_values, r.history_values));
  EXPECT_TRUE(bitwise_equal(c.particles.x, r.particles.x));
}

TEST(Checkpoint, TruncatedOrWrongKindOfFile) {
  const fs::path dir = testing::scratch_dir();
  std::vector<dem::PairForce> pairs;
  const dem::System s = testing::sample_system(pairs, 5);
  const fs::path file = dir / "c.h5";
  write_checkpoint(file, make_checkpoint(s, {"run-A", "", ""}));
  // a snapshot is not a checkpoint
  const fs::path snap = dir / "snap.h5";
  write_snapshot(snap, make_snapshot(s, pairs, {"run-A", "", ""}));
  try {
    (void)read_checkpoint(snap);
    ADD_FAILURE() << "read a snapshot as a checkpoint";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("\"cgcm-snapshot\", expected \"cgcm-checkpoint\""), std::string::npos) << e.what();
  }
  fs::resize_file(file, fs::file_size(file) / 2);
  try {
    (void)read_checkpoint(file);
    ADD_FAILURE() << "read a truncated checkpoint";
  } catch (const IoError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_NE(std::string(e.what()).find("c.h5"), std::string::npos);
  }
}

TEST(Checkpoint, AnotherRunsCheckpointIsNotOverwritten) {
  const fs::path dir = testing::scratch_dir();
  std::vector<dem::PairForce> pairs;
  const dem::System s = testing::sample_system(pairs, 5);
  write_checkpoint(checkpoint_path(dir), make_checkpoint(s, {"run-A", "", ""}));
  EXPECT_THROW(write_checkpoint(checkpoint_path(dir), make_checkpoint(s, {"run-B", "", ""})), IoError);
  EXPECT_EQ(read_checkpoint(checkpoint_path(dir)).run.run_id, "run-A");
  write_checkpoint(checkpoint_path(dir), make_checkpoint(s, {"run-B", "", ""}), {.overwrite_foreign = true});
  EXPECT_EQ(read_checkpoint(checkpoint_path(dir)).run.run_id, "run-B");
}

}  // namespace
}  // namespace cgcm::io
