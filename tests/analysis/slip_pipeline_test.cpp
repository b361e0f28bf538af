// The (phi, T, u_slip) path through the whole pipeline on synthetic snapshots written with
// cgcm_io's writer: a gas velocity field "u_g" on the mapping mesh, read back by
// analyze_runs, binned by u_slip.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "figures/analysis/analyze.hpp"
#include "solver/io/snapshot.hpp"
#include "test_helpers.hpp"

using namespace cgcm::analysis;
using cgcm::analysis::testing::add_particle;
namespace fs = std::filesystem;

TEST(SlipPipeline, GasVelocityFromSnapshotsIsBinnedBySlip) {
  const double d = 1e-4;
  const fs::path dir = fs::path(CGCM_TEST_OUT) / "slip_snapshots";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::mt19937_64 rng(23);
  std::normal_distribution<double> g(0.0, 0.01);
  // 15 d box, 5^3 cells of 3 d, 27 particles per cell on a lattice of spacing 1 d.
  // Gas velocity: cells with even i carry u_g = (0, 0, 0.2), odd i (0, 0, 0.6) [m/s]; the
  // particles' mean velocity is 0 up to the fluctuations, so u_slip is ~0.2 or ~0.6.
  const int sites = 15;
  for (int snap = 0; snap < 3; ++snap) {
    cgcm::io::Snapshot s;
    s.run = {"slip-test-run", "synthetic", "0"};
    s.time = 1e-3 * snap;
    s.dt = 1e-6;
    s.step = static_cast<std::uint64_t>(100 * (snap + 1));
    s.box_length = {sites * d, sites * d, sites * d};
    for (int c = 0; c < sites; ++c) {
      for (int b = 0; b < sites; ++b) {
        for (int a = 0; a < sites; ++a) {
          add_particle(s, {(a + 0.5) * d, (b + 0.5) * d, (c + 0.5) * d}, 0.3 * d, {g(rng), g(rng), g(rng)});
        }
      }
    }
    const MappingMesh mesh(s.box_length, 3 * d);
    cgcm::io::GasFields gas;
    gas.grid = mesh.grid();
    cgcm::io::CellField ug{"u_g", "m/s", 3, std::vector<double>(3 * mesh.n_cells(), 0.0)};
    for (std::size_t cell = 0; cell < mesh.n_cells(); ++cell) ug.values[3 * cell + 2] = mesh.ijk(cell)[0] % 2 ? 0.6 : 0.2;
    gas.fields.push_back(ug);
    s.gas = gas;
    cgcm::io::write_snapshot(cgcm::io::snapshot_path(dir, s.step), s, {false, false});
  }
  AnalysisOptions opt;
  opt.min_count = 1;
  opt.diameter = d;  // the particles are 0.6 d: the mesh is 3 d of the nominal d, 5^3 cells
  opt.fields.mapping = Mapping::centre;
  opt.u_slip_bins = 2;  // [0, ~0.6) split near 0.3
  const AnalysisResult r = analyze_runs({dir}, opt);
  ASSERT_EQ(r.n_snapshots, 3u);
  EXPECT_EQ(r.n_samples, 3u * 125u);
  ASSERT_TRUE(r.phi_T_slip.has_value());
  // Sum over the slip bins: the 75 + 50 cells per snapshot with u_slip ~0.2 / ~0.6 (the
  // odd-i cells above the 99.5 % quantile edge fall outside the axis).
  std::size_t low = 0, high = 0;
  for (const Bin& b : r.phi_T_slip->bins) {
    (b.index[2] == 0 ? low : high) += b.count;
    if (b.index[2] == 0) {
      EXPECT_NEAR(b[Q::u_slip].mean, 0.2, 0.01);
    } else {
      EXPECT_NEAR(b[Q::u_slip].mean, 0.6, 0.01);
    }
  }
  const std::size_t outside_T = r.phi_T.samples_outside;  // T outside its 0.5-99.5 % quantile axis
  EXPECT_EQ(low + high + r.phi_T_slip->samples_outside, r.n_samples);
  EXPECT_GE(low, 3u * 75u - outside_T);
  EXPECT_LE(low, 3u * 75u);
  EXPECT_GT(high, 0u);
  EXPECT_LE(high, 3u * 50u);
  // Without a gas field there is no slip binning.
  const MappingMesh mesh({sites * d, sites * d, sites * d}, 4 * d);  // other cell counts
  const cgcm::io::Snapshot s0 = cgcm::io::read_snapshot(find_snapshots(dir).snapshots[0]);
  EXPECT_TRUE(gas_velocity(s0, mesh).empty());
  EXPECT_EQ(gas_velocity(s0, MappingMesh(s0.box_length, 3 * d)).size(), 125u);
}
