// On snapshots of an actual `cgcm run` (granular gas, phi = 0.3, no gas, no gravity): the
// kinetic identity rho_s phi T = (1/3) tr sigma_kin per cell, and the collisional virial
// raising the pressure above the kinetic one, p / (rho_s phi T) > 1 at phi = 0.3.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "figures/analysis/analyze.hpp"
#include "solver/io/snapshot.hpp"

using namespace cgcm::analysis;
namespace fs = std::filesystem;

namespace {
// One run per test process (ctest runs every TEST in its own process, possibly in
// parallel: each test gets its own directory).
fs::path run_dir(const std::string& name) {
  const fs::path out = fs::path(CGCM_TEST_OUT) / ("granular_gas_run_" + name);
  fs::remove_all(out);
  const std::string cmd = std::string("'") + CGCM_EXE + "' run '" + CGCM_SCENE_DIR +
                          "/granular_gas_phi0.3.toml' --out '" + out.string() +
                          "' --set run.duration=3e-3 --set run.snapshot_interval=2.5e-4 --quiet";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("cgcm run failed: " + cmd);
  return out;
}
}  // namespace

TEST(RunSnapshots, KineticIdentityPerCell) {
  const RunSource src = find_snapshots(run_dir("identity"));
  ASSERT_GE(src.snapshots.size(), 10u);
  const cgcm::io::Snapshot snap = cgcm::io::read_snapshot(src.snapshots.back());
  ASSERT_GT(snap.contacts.size(), 0u);
  const MappingMesh mesh(snap.box_length, 3 * 2 * snap.radius[0]);
  for (Mapping mapping : {Mapping::divided, Mapping::centre}) {
    const CellFields f = compute_cell_fields(snap, mesh, {mapping, PairSplit::half_half});
    std::size_t cells = 0;
    for (std::size_t c = 0; c < f.n_cells; ++c) {
      if (!(f.count[c] > 0.0)) continue;
      ++cells;
      ASSERT_GT(f.T[c], 0.0);
      EXPECT_NEAR(f.rho_s[c] * f.phi[c] * f.T[c] / third_trace(f.sigma_kin[c]), 1.0, 1e-12) << "cell " << c;
    }
    EXPECT_EQ(cells, f.n_cells);  // phi = 0.3 with ~13 particles per cell: none empty
  }
}

TEST(RunSnapshots, CollisionalPressureExceedsKineticAtPhi03) {
  AnalysisOptions opt;
  opt.min_count = 50;
  const fs::path out = fs::path(CGCM_TEST_OUT) / "granular_gas_analysis";
  fs::remove_all(out);
  const AnalysisResult r = analyze_runs({run_dir("pressure")}, opt, out / "fields");
  EXPECT_GE(r.n_snapshots, 10u);
  EXPECT_EQ(r.mesh_n[0], 7u);  // 20 d / 3 d -> 7 cells
  // Pooled over the cells with 0.27 <= phi < 0.33: sum p / sum rho_s phi T.
  double p = 0.0, pk = 0.0;
  std::size_t n = 0;
  for (const Bin& b : r.phi_T.bins) {
    if (r.phi_T.axes[0].lower(b.index[0]) < 0.27 - 1e-9 || r.phi_T.axes[0].upper(b.index[0]) > 0.33 + 1e-9) continue;
    p += b[Q::p].pooled * static_cast<double>(b.count);
    pk += b[Q::rho_phi_T].pooled * static_cast<double>(b.count);
    n += b.count;
    // binned kinetic identity
    EXPECT_NEAR(b[Q::p_kin].mean / b[Q::rho_phi_T].mean, 1.0, 1e-12);
  }
  ASSERT_GT(n, 500u);
  const double ratio = p / pk;
  std::printf("p / (rho_s phi T) at phi in [0.27, 0.33): %.3f over %zu cell samples\n", ratio, n);
  EXPECT_GT(ratio, 1.0);
  // Tables are written with their headers.
  write_tables(r, out);
  for (const char* name : {"bins_phi_T.csv", "bins_phi_T_div.csv", "pressure.csv", "bulk_viscosity.csv",
                           "pte_balance.csv", "shear_viscosity.csv", "dropped_bins.csv"}) {
    std::ifstream is(out / name);
    ASSERT_TRUE(is) << name;
    std::string l1, l2;
    std::getline(is, l1);
    std::getline(is, l2);
    EXPECT_EQ(l1.rfind("# cgcm-analyze", 0), 0u) << name;
    EXPECT_NE(l2.find("granular_gas_run_pressure (12 snapshots, mesh 7x7x7);"), std::string::npos) << name << ": " << l2;
  }
  EXPECT_TRUE(fs::exists(out / "fields" / "run0_granular_gas_run_pressure" / "fields.pvd"));
}

// Warm-up snapshots (time < t_min) are left out of the bins but kept in the per-snapshot
// series; the series' domain-mean phi is the run's phi (the cells tile the box) and a
// cooling granular gas shows a falling T.
TEST(RunSnapshots, WarmupLeftOutAndSnapshotSeries) {
  AnalysisOptions opt;
  opt.min_count = 50;
  opt.t_min = 1.1e-3;  // snapshots every 2.5e-4 s: 4 before, 8 from 1.25e-3 s on
  const AnalysisResult r = analyze_runs({run_dir("warmup")}, opt);
  EXPECT_EQ(r.n_snapshots_skipped, 4u);
  EXPECT_EQ(r.n_snapshots, 8u);
  ASSERT_EQ(r.series.size(), 12u);
  for (std::size_t k = 0; k < r.series.size(); ++k) {
    EXPECT_EQ(r.series[k].analysed, k >= 4) << k;
    EXPECT_NEAR(r.series[k].phi_mean, 0.3, 0.01) << k;
    EXPECT_GT(r.series[k].phi_std, 0.0);
    EXPECT_TRUE(std::isnan(r.series[k].u_slip_mean));  // no gas
  }
  EXPECT_LT(r.series.back().T_mean, 0.8 * r.series.front().T_mean);  // cooling
  opt.t_min = 1.0;
  EXPECT_THROW((void)analyze_runs({run_dir("warmup_all")}, opt), std::runtime_error);
}
