// Fig. 20's paired mesh comparison (figures/panels/mesh_pairs.hpp, label unit): the statistic
// by hand, and on synthetic tables of two meshes that share every snapshot's fluctuation (as
// two analyses of the same snapshots do): the paired se is far below the unpaired one, and
// fig20/trend_with_mesh passes with a true trend, fails without one, and reports "not enough
// data" without pressure_per_snapshot.csv.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "closures/lun1984.hpp"
#include "figures/analysis/analyze.hpp"
#include "figures/analysis/csv_table.hpp"
#include "figures/panels/figure.hpp"
#include "figures/panels/mesh_pairs.hpp"
#include "synthetic.hpp"

namespace fs = std::filesystem;
namespace fg = cgcm::figures;
namespace an = cgcm::analysis;

namespace {

fg::MeshSnapshots by_hand(double mesh_d, const std::vector<std::vector<double>>& r, double count) {
  fg::MeshSnapshots m;
  m.mesh_d = mesh_d;
  for (std::size_t i = 0; i < r.size(); ++i) {
    for (std::size_t s = 0; s < r[i].size(); ++s) {
      m.r[static_cast<long>(i)][static_cast<long>(s)] = {r[i][s], count};
      m.time[static_cast<long>(s)] = 0.5 * static_cast<double>(s);
      m.run[static_cast<long>(s)] = 0;
    }
  }
  return m;
}

double var(const std::vector<double>& v) {
  double m = 0.0, ss = 0.0;
  for (double x : v) m += x / static_cast<double>(v.size());
  for (double x : v) ss += (x - m) * (x - m);
  return ss / static_cast<double>(v.size() - 1);
}

}  // namespace

TEST(MeshPairs, PairedDifferenceByHand) {
  // Two phi bins, three snapshots. Bin 0: d = 0.1, 0.2, 0.0 (mean 0.1); bin 1: d = 0.3, 0.2,
  // 0.3 (mean 0.8/3). Cells: mesh a 30 per snapshot in bin 0, 20 in bin 1; mesh b 10 and 30:
  // W_0 = min(90, 30) = 30, W_1 = min(60, 90) = 60, weights 1/3, 2/3.
  fg::MeshSnapshots a = by_hand(3, {{1.0, 1.2, 0.8}, {2.0, 2.1, 2.2}}, 0);
  fg::MeshSnapshots b = by_hand(5, {{0.9, 1.0, 0.8}, {1.7, 1.9, 1.9}}, 0);
  for (auto& [s, v] : a.r[0]) v.count = 30;
  for (auto& [s, v] : a.r[1]) v.count = 20;
  for (auto& [s, v] : b.r[0]) v.count = 10;
  for (auto& [s, v] : b.r[1]) v.count = 30;
  const fg::PairedDifference d = fg::paired_difference(a, b);
  ASSERT_TRUE(d.problem.empty()) << d.problem;
  ASSERT_EQ(d.bins.size(), 2u);
  EXPECT_EQ(d.n_snapshots, 3u);
  EXPECT_DOUBLE_EQ(d.bins[0].weight, 30.0);
  EXPECT_DOUBLE_EQ(d.bins[1].weight, 60.0);
  EXPECT_NEAR(d.bins[0].mean, 0.1, 1e-14);
  EXPECT_NEAR(d.bins[0].se, std::sqrt(0.01 / 3.0), 1e-14);
  EXPECT_NEAR(d.bins[0].corr, 1.0, 1e-12);  // a - mean a = 2 (b - mean b)
  // D = 0.1/3 + (2/3)(0.8/3) = 0.19/0.9
  EXPECT_NEAR(d.value, 0.19 / 0.9, 1e-14);
  // every bin holds every snapshot: se = sd of the per-snapshot weighted d (0.21 + 2/90,
  // 0.21 - 1/90, 0.21 - 1/90 about 0.19/0.9) over sqrt(3) = 1/90
  EXPECT_NEAR(d.se, 1.0 / 90.0, 1e-14);
  // lag-1 autocorrelation of the residuals (2, -1, -1)/90: (2 (-1) + (-1)(-1)) / 6
  EXPECT_NEAR(d.lag1, -1.0 / 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(d.se_factor, 1.0);
  // unpaired: sqrt(sum w^2 (var a + var b) / n)
  const double u0 = (var({1.0, 1.2, 0.8}) + var({0.9, 1.0, 0.8})) / 3, u1 = (var({2.0, 2.1, 2.2}) + var({1.7, 1.9, 1.9})) / 3;
  EXPECT_NEAR(d.se_unpaired, std::sqrt(u0 / 9 + 4 * u1 / 9), 1e-14);

  // A snapshot missing on one mesh in bin 0: that bin pairs 2 snapshots, bin 1 still 3.
  fg::MeshSnapshots b2 = b;
  b2.r[0].erase(2);
  const fg::PairedDifference d2 = fg::paired_difference(a, b2);
  ASSERT_EQ(d2.bins.size(), 2u);
  EXPECT_EQ(d2.bins[0].n, 2u);
  EXPECT_EQ(d2.bins[1].n, 3u);
  EXPECT_NEAR(d2.bins[0].mean, 0.15, 1e-14);
  // one bin alone: se is that bin's se (residual weights 1 / sqrt(n (n - 1)))
  fg::MeshSnapshots a1 = a, b1 = b;
  a1.r.erase(1);
  b1.r.erase(1);
  EXPECT_NEAR(fg::paired_difference(a1, b1).se, std::sqrt(0.01 / 3.0), 1e-14);

  // Not the same snapshots: refused with a reason.
  fg::MeshSnapshots b3 = b;
  b3.time[1] = 0.7;
  EXPECT_NE(fg::paired_difference(a, b3).problem.find("not the same snapshots"), std::string::npos);
  // Positively correlated residuals in time inflate se: d rising over 40 snapshots.
  std::vector<double> ra, rb;
  for (int s = 0; s < 40; ++s) ra.push_back(1.0 + 0.01 * s), rb.push_back(1.0);
  const fg::PairedDifference dt = fg::paired_difference(by_hand(3, {ra}, 10), by_hand(5, {rb}, 10));
  EXPECT_GT(dt.lag1, 2.0 / std::sqrt(40.0));
  EXPECT_NEAR(dt.se_factor, std::sqrt((1 + dt.lag1) / (1 - dt.lag1)), 1e-12);
  EXPECT_NEAR(dt.se, dt.se_factor * std::sqrt(var(ra) / 40.0), 1e-12);
}

namespace {

// Tables of the Fr_p = 65, <phi> = 0.1 run on meshes 3 d and 5 d, written by write_tables from
// (phi, T, div) bins built here: 8 phi bins (0.09-0.33), 4 T bins, one div bin holding 0, 20
// snapshots. Per snapshot r = p / (rho_s T H_Lun) = r_mesh (1 + c_is + e), with c_is ~ N(0,
// 0.05) the snapshot's fluctuation in phi bin i, shared by both meshes and all T bins (the
// same particles), and e ~ N(0, 0.02) independent per bin and mesh; r_mesh = 1 on the 3 d
// mesh, 1 - trend on the 5 d mesh.
struct Fixture {
  fs::path dir, index;
};

Fixture write_correlated(const std::string& name, double trend, unsigned seed) {
  Fixture f;
  f.dir = fs::path(CGCM_TEST_OUT) / ("fig20_paired_" + name);
  fs::remove_all(f.dir);
  cgcm::test::SynthRun run{"Fr65_phi0.1", cgcm::test::make_case(75e-6, 9.81, 0.1, 0.0), {3.0, 5.0}};
  cgcm::test::SynthOptions o;
  o.snapshots = 20;
  f.index = cgcm::test::write_synthetic_index(f.dir, {run}, o);
  const auto pr = fg::load_index(f.index).runs.at(0).params();
  const int n_snap = 20;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  const an::Axis phi_axis{an::Q::phi, 0.0, 0.63, 21, false};
  const an::Axis T_axis{an::Q::T, 1e-5, 1e-1, 4, true};
  const an::Axis div_axis{an::Q::div_u, -1.0, 1.0, 1, false};
  std::vector<std::vector<double>> common(8, std::vector<double>(n_snap));
  for (auto& c : common)
    for (double& x : c) x = 0.05 * n01(rng);
  for (double mesh : {3.0, 5.0}) {
    an::AnalysisResult res;
    res.options.cells_per_d = mesh;
    res.options.min_count = 100;
    an::RunSource src;
    src.dir = f.dir / "runs" / run.name;
    for (int s = 0; s < n_snap; ++s) src.snapshots.push_back(src.dir / ("hdf5/snapshot_" + std::to_string(s) + ".h5"));
    res.runs.push_back(src);
    res.n_snapshots = n_snap;
    for (int s = 0; s < n_snap; ++s) {
      an::SnapshotStats st;
      st.time = 0.5 * run.c.tau_st * s;  // 0.5 tau_p^St apart, as the profiles write them
      st.analysed = true;
      res.series.push_back(st);
      res.analysed_series.push_back(static_cast<std::size_t>(s));
    }
    res.phi_T_div.axes = {phi_axis, T_axis, div_axis};
    const std::size_t cells = mesh == 3.0 ? 30 : 8;
    for (std::size_t i = 0; i < 8; ++i) {
      const double phi = 0.5 * (phi_axis.lower(i + 3) + phi_axis.upper(i + 3));
      const double H = cgcm::closures::lun1984::pressure(phi, 1.0, pr) / pr.rho_s;
      for (std::size_t j = 0; j < T_axis.n; ++j) {
        an::Bin b;
        b.index = {i + 3, j, 0};
        const double T = std::sqrt(T_axis.lower(j) * T_axis.upper(j));
        for (int s = 0; s < n_snap; ++s) {
          std::array<double, an::n_quantities> q{};
          q[static_cast<std::size_t>(an::Q::phi)] = phi;
          q[static_cast<std::size_t>(an::Q::T)] = T;
          q[static_cast<std::size_t>(an::Q::rho_s)] = pr.rho_s;
          const double r = (mesh == 3.0 ? 1.0 : 1.0 - trend) * (1.0 + common[i][s] + 0.02 * n01(rng));
          q[static_cast<std::size_t>(an::Q::p)] = r * pr.rho_s * T * H;
          q[static_cast<std::size_t>(an::Q::rho_phi_T)] = pr.rho_s * phi * T;
          b.snapshot_means.push_back(q);
          b.snapshot_counts.push_back(cells);
          b.snapshot_ids.push_back(static_cast<std::size_t>(s));
          b.count += cells;
        }
        b.n_snapshots = n_snap;
        for (std::size_t k = 0; k < an::n_quantities; ++k) {
          std::vector<double> v;
          for (const auto& m : b.snapshot_means) v.push_back(m[k]);
          b.stat[k] = an::mean_and_se(v);
        }
        res.phi_T_div.bins.push_back(std::move(b));
      }
    }
    res.div_groups = an::extract_div_groups(res.phi_T_div);
    an::write_tables(res, f.dir / ("analysis/" + run.name + "/mesh" + std::to_string(static_cast<int>(mesh))));
  }
  return f;
}

fg::PairedDifference from_files(const Fixture& f) {
  const auto pr = fg::load_index(f.index).runs.at(0).params();
  const auto H = [&](double phi) { return cgcm::closures::lun1984::pressure(phi, 1.0, pr) / pr.rho_s; };
  std::vector<fg::MeshSnapshots> m;
  for (int mesh : {3, 5}) {
    const fs::path d = f.dir / "analysis/Fr65_phi0.1" / ("mesh" + std::to_string(mesh));
    m.push_back(fg::mesh_snapshots(an::read_csv_table(d / "pressure.csv"),
                                   an::read_csv_table(d / "pressure_per_snapshot.csv"), H, 0.1, mesh));
  }
  return fg::paired_difference(m[0], m[1]);
}

fg::Check fig20_check(const Fixture& f) {
  fg::Options opt;
  opt.check = true;
  opt.png = false;
  opt.only = {20};
  const auto s = fg::run_figures(f.index, f.dir / "out", opt);
  for (const auto& c : s.checks) {
    if (c.figure == "fig20" && c.name == "trend_with_mesh") {
      std::cout << fg::status_name(c.status) << ": " << c.detail << "\n";
      return c;
    }
  }
  ADD_FAILURE() << "no fig20/trend_with_mesh";
  return {};
}

}  // namespace

TEST(MeshPairs, SharedSnapshotFluctuationTrendFoundOnlyByPairs) {
  const double trend = 0.01;  // 1 % lower p/(rho_s T) on the 5 d mesh
  const Fixture f = write_correlated("trend", trend, 7);
  const fg::PairedDifference d = from_files(f);
  ASSERT_TRUE(d.problem.empty()) << d.problem;
  ASSERT_EQ(d.bins.size(), 8u);  // phi bins 0.09-0.33, mean phi 0.105-0.315 >= 0.1
  EXPECT_EQ(d.n_snapshots, 20u);
  for (const fg::PhiPair& b : d.bins) EXPECT_GT(b.corr, 0.7) << b.i_phi;  // the shared c_is
  // The shared fluctuation cancels in the pairs: the paired se is several times smaller.
  std::printf("paired se %.5f, unpaired se %.5f, D %.5f\n", d.se, d.se_unpaired, d.value);
  EXPECT_LT(d.se, d.se_unpaired / 3.0);
  // r = 1 + c + e and (1 - trend)(1 + c + e'): D = trend (1 + mean c) + noise.
  EXPECT_NEAR(d.value, trend, 4 * d.se);
  // The unpaired se could not have told this trend from none; the paired one does.
  EXPECT_LT(d.value, 3 * d.se_unpaired);
  const fg::Check c = fig20_check(f);
  EXPECT_EQ(c.status, fg::Status::pass);
  EXPECT_NEAR(c.statistic, d.value, 1e-12);
  EXPECT_NEAR(c.threshold, 3 * d.se, 1e-12);
  EXPECT_NE(c.detail.find("paired"), std::string::npos);
}

TEST(MeshPairs, SharedSnapshotFluctuationNoTrendFails) {
  const Fixture f = write_correlated("none", 0.0, 7);
  const fg::PairedDifference d = from_files(f);
  EXPECT_LT(d.se, d.se_unpaired / 3.0);
  EXPECT_LT(std::abs(d.value), 3 * d.se);
  EXPECT_EQ(fig20_check(f).status, fg::Status::fail);
}

TEST(MeshPairs, WithoutPerSnapshotTablesNotEnoughData) {
  const Fixture f = write_correlated("old_tables", 0.01, 7);
  fs::remove(f.dir / "analysis/Fr65_phi0.1/mesh5/pressure_per_snapshot.csv");
  const fg::Check c = fig20_check(f);
  EXPECT_EQ(c.status, fg::Status::not_enough_data);
  EXPECT_NE(c.detail.find("pressure_per_snapshot.csv is needed"), std::string::npos) << c.detail;
  EXPECT_NE(c.detail.find("mesh 5 d"), std::string::npos) << c.detail;
}
