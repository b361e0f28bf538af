// pressure_per_snapshot.csv through the whole pipeline (snapshots written with cgcm_io's
// writer, read back by analyze_runs): aggregated over its snapshots, every (i_phi, i_T)
// group gives back the pressure.csv row (count, n_snapshots, p, p/(rho_s T), their se) to
// round-off of the %.10g text, and the snapshot, run and time columns are those of
// snapshot_series.csv's analysed rows. Hand-built snapshots rather than a `cgcm run`: the
// identity is the analysis' own bookkeeping, and the test then needs no solver.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <string>

#include "figures/analysis/analyze.hpp"
#include "figures/analysis/csv_table.hpp"
#include "solver/io/snapshot.hpp"
#include "test_helpers.hpp"

using namespace cgcm::analysis;
using cgcm::analysis::testing::add_pair;
using cgcm::analysis::testing::add_particle;
namespace fs = std::filesystem;

TEST(PressurePerSnapshot, AggregatesToThePressureTable) {
  // 15 d box (5^3 cells of 3 d), 1900 particles of diameter d at uniform random positions
  // (phi ~ 0.3 on average, Poisson spread over cells), Gaussian velocities with a different
  // spread per snapshot (so T bins differ between snapshots), and a repulsive pair force
  // between particles 2k and 2k + 1 (so p differs from rho_s phi T). 10 snapshots, the first
  // two before t_min: the realisation index is not the file index.
  const double d = 1e-4, L = 15 * d;
  const fs::path dir = fs::path(CGCM_TEST_OUT) / "per_snapshot_snapshots";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int snap = 0; snap < 10; ++snap) {
    cgcm::io::Snapshot s;
    s.run = {"per-snapshot-test-run", "synthetic", "0"};
    s.time = 1e-3 * snap;
    s.dt = 1e-6;
    s.step = static_cast<std::uint64_t>(100 * (snap + 1));
    s.box_length = {L, L, L};
    std::normal_distribution<double> g(0.0, 0.01 * (1.0 + 0.3 * (snap % 4)));
    for (int i = 0; i < 1900; ++i) {
      add_particle(s, {L * u01(rng), L * u01(rng), L * u01(rng)}, 0.5 * d, {g(rng), g(rng), g(rng)});
    }
    for (std::uint32_t i = 0; i + 1 < 1900; i += 2) {
      cgcm::Vec3 r = s.position[i] - s.position[i + 1];
      for (int a = 0; a < 3; ++a) r[a] -= L * std::round(r[a] / L);  // minimum image
      add_pair(s, i, i + 1, r, (1e-7 * u01(rng) / cgcm::norm(r)) * r);
    }
    cgcm::io::write_snapshot(cgcm::io::snapshot_path(dir, s.step), s, {false, false});
  }
  AnalysisOptions opt;
  opt.min_count = 20;
  opt.diameter = d;
  opt.t_min = 1.5e-3;
  opt.div_bins = 1;  // every sample in the div u_s bin holding 0: 1000 samples fill (phi, T) bins
  opt.T_bins_per_decade = 2;
  const fs::path out = fs::path(CGCM_TEST_OUT) / "per_snapshot_analysis";
  fs::remove_all(out);
  const AnalysisResult r = analyze_runs({dir}, opt);
  ASSERT_EQ(r.n_snapshots_skipped, 2u);
  ASSERT_EQ(r.n_snapshots, 8u);
  write_tables(r, out);
  const CsvTable pt = read_csv_table(out / "pressure.csv");
  const CsvTable ps = read_csv_table(out / "pressure_per_snapshot.csv");
  const CsvTable ss = read_csv_table(out / "snapshot_series.csv");
  EXPECT_EQ(ps.title.rfind("cgcm-analyze: pressure per snapshot", 0), 0u);
  ASSERT_GE(ps.meta.size(), 5u);
  EXPECT_NE(ps.meta[0].find("per_snapshot_snapshots (10 snapshots, mesh 5x5x5);"), std::string::npos) << ps.meta[0];
  EXPECT_EQ(ps.columns.at(ps.column("time")).unit, "s");
  EXPECT_EQ(ps.columns.at(ps.column("p")).unit, "Pa");
  EXPECT_EQ(ps.columns.at(ps.column("rho_s_T")).unit, "Pa");

  // snapshot -> (run, time) from the analysed rows of snapshot_series.csv, in order
  std::vector<std::pair<double, double>> analysed;
  for (std::size_t i = 0; i < ss.rows.size(); ++i) {
    if (ss.rows[i][ss.column("analysed")] == 1.0) analysed.push_back({ss.rows[i][ss.column("run")], ss.rows[i][ss.column("time")]});
  }
  ASSERT_EQ(analysed.size(), 8u);

  struct Agg {
    double count = 0, n = 0, p = 0, p2 = 0, r = 0, r2 = 0;
    std::set<long> snaps;
  };
  std::map<std::pair<long, long>, Agg> agg;
  for (const auto& row : ps.rows) {
    const long s = std::lround(row[ps.column("snapshot")]);
    ASSERT_GE(s, 0);
    ASSERT_LT(s, 8);
    EXPECT_EQ(row[ps.column("run")], analysed[static_cast<std::size_t>(s)].first);
    EXPECT_EQ(row[ps.column("time")], analysed[static_cast<std::size_t>(s)].second);
    Agg& a = agg[{std::lround(row[ps.column("i_phi")]), std::lround(row[ps.column("i_T")])}];
    EXPECT_TRUE(a.snaps.insert(s).second) << "snapshot " << s << " twice in one bin";
    const double p = row[ps.column("p")], q = p / row[ps.column("rho_s_T")];
    a.count += row[ps.column("count")];
    a.n += 1;
    a.p += p, a.p2 += p * p, a.r += q, a.r2 += q * q;
  }
  ASSERT_EQ(agg.size(), pt.rows.size());
  ASSERT_GE(pt.rows.size(), 3u);
  const auto se = [](double sum, double sum2, double n) {
    const double m = sum / n;
    return std::sqrt((sum2 - n * m * m) / (n - 1)) / std::sqrt(n);
  };
  for (const auto& row : pt.rows) {
    const auto key = std::make_pair(std::lround(row[pt.column("i_phi")]), std::lround(row[pt.column("i_T")]));
    ASSERT_TRUE(agg.count(key)) << key.first << "," << key.second;
    const Agg& a = agg.at(key);
    EXPECT_EQ(a.count, row[pt.column("count")]);
    EXPECT_EQ(a.n, row[pt.column("n_snapshots")]);
    const double p = row[pt.column("p")], q = row[pt.column("p_over_rho_s_T")];
    EXPECT_NEAR(a.p / a.n, p, 1e-9 * std::abs(p));
    EXPECT_NEAR(a.r / a.n, q, 1e-9 * std::abs(q));
    if (a.n >= 2) {
      // se from sums of squares: looser, cancellation in sum2 - n m^2
      EXPECT_NEAR(se(a.p, a.p2, a.n), row[pt.column("p_se")], 1e-6 * row[pt.column("p_se")] + 1e-12 * std::abs(p));
      EXPECT_NEAR(se(a.r, a.r2, a.n), row[pt.column("p_over_rho_s_T_se")],
                  1e-6 * row[pt.column("p_over_rho_s_T_se")] + 1e-12 * std::abs(q));
    }
  }
}
