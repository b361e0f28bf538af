// RunOutput: the files of a run in one directory (VTK series, HDF5 snapshots with gas
// fields, checkpoint), refusal to start over another run's output, resume; RunInfo helpers.
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>

#include "solver/io/checkpoint.hpp"
#include "solver/io/error.hpp"
#include "solver/io/pvd_index.hpp"
#include "solver/io/run_output.hpp"
#include "solver/io/snapshot.hpp"
#include "tests/io/sample_system.hpp"
#include "tests/io/test_helpers.hpp"

namespace cgcm::io {
namespace {

namespace fs = std::filesystem;

TEST(RunInfo, IdsAreUniqueAndHashesStable) {
  const std::string a = make_run_id(), b = make_run_id();
  EXPECT_NE(a, b);
  EXPECT_EQ(a.size(), std::string("20261213T130501Z-9f3c0a1b2c3d4e5f").size());
  EXPECT_EQ(hash_text(""), "cbf29ce484222325");   // FNV-1a 64 offset basis
  EXPECT_EQ(hash_text("a"), "af63dc4c8601ec8c");  // published FNV-1a test vector
  EXPECT_FALSE(cgcm_version().empty());
}

struct Fixture {
  std::vector<dem::PairForce> pairs;
  dem::System system = testing::sample_system(pairs, 2);
  CellGrid grid;
  std::vector<double> phi = std::vector<double>(8, 0.4), ug = std::vector<double>(24, 0.1);
  std::vector<FieldView> fields;
  Fixture() {
    grid.n = {2, 2, 2};
    for (std::size_t d = 0; d < 3; ++d) grid.spacing[d] = system.box().length[static_cast<int>(d)] / 2.0;
    fields = {{"phi", "1", 1, phi}, {"u_g", "m/s", 3, ug}};
  }
  void advance(RunOutput& out, int snapshots) {
    for (int k = 0; k < snapshots; ++k) {
      system.step_and_record(pairs);
      out.snapshot(system, pairs, &grid, fields);
    }
  }
};

TEST(RunOutput, WritesEveryKindOfFile) {
  const fs::path dir = testing::scratch_dir();
  Fixture f;
  RunOutput out(dir, {"run-A", "scene = 1\n", hash_text("scene = 1\n")});
  f.advance(out, 3);
  const fs::path ck = out.checkpoint(f.system);
  EXPECT_EQ(PvdIndex::read(dir / "particles.pvd").entries.size(), 3u);
  EXPECT_EQ(PvdIndex::read(dir / "fields.pvd").entries.size(), 3u);
  const Snapshot s = read_snapshot(out.snapshot_file(f.system.steps()));
  EXPECT_EQ(s.step, f.system.steps());
  EXPECT_EQ(s.run.scene_hash, hash_text("scene = 1\n"));
  ASSERT_TRUE(s.gas.has_value());
  ASSERT_EQ(s.gas->fields.size(), 2u);
  EXPECT_EQ(s.gas->fields[1].name, "u_g");
  EXPECT_EQ(s.gas->fields[1].components, 3);
  EXPECT_EQ(s.gas->fields[1].values, f.ug);
  EXPECT_EQ(read_checkpoint(ck).step, f.system.steps());
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
}

TEST(RunOutput, AnotherRunCannotStartInTheDirectory) {
  const fs::path dir = testing::scratch_dir();
  Fixture f;
  {
    RunOutput out(dir, {"run-A", "", ""});
    f.advance(out, 2);
    out.checkpoint(f.system);
  }
  EXPECT_THROW(RunOutput(dir, {"run-B", "", ""}), IoError);
  EXPECT_THROW(RunOutput(dir, {"run-B", "", ""}, {.vtk = false}), IoError);  // the checkpoint is guarded too
  EXPECT_EQ(read_checkpoint(checkpoint_path(dir)).run.run_id, "run-A");
  RunOutput forced(dir, {"run-B", "", ""}, {.overwrite_foreign = true});
  f.advance(forced, 1);
  EXPECT_EQ(PvdIndex::read(dir / "particles.pvd").run_id.value_or(""), "run-B");
}

TEST(RunOutput, ResumedRunContinuesItsIndices) {
  const fs::path dir = testing::scratch_dir();
  Fixture f;
  double t_checkpoint = 0;
  std::optional<dem::System> at_checkpoint;
  std::uint64_t last_before_crash = 0;
  {
    RunOutput out(dir, {"run-A", "", ""});
    f.advance(out, 2);
    out.checkpoint(f.system);
    t_checkpoint = f.system.time();
    at_checkpoint.emplace(f.system);  // stands in for the restart from the checkpoint
    f.advance(out, 2);                // written after the checkpoint, then "crashed"
    last_before_crash = f.system.steps();
  }
  RunOutput again(dir, {"run-A", "", ""});
  again.resume_at(t_checkpoint);
  EXPECT_EQ(PvdIndex::read(dir / "particles.pvd").entries.size(), 2u);
  f.system = *at_checkpoint;
  f.advance(again, 3);  // rewrites the two files written after the checkpoint, adds one
  EXPECT_GT(f.system.steps(), last_before_crash);
  const auto entries = PvdIndex::read(dir / "particles.pvd").entries;
  ASSERT_EQ(entries.size(), 5u);
  EXPECT_EQ(entries.back().time, f.system.time());
  EXPECT_EQ(read_snapshot(again.snapshot_file(last_before_crash)).run.run_id, "run-A");
}

}  // namespace
}  // namespace cgcm::io
