// cgcm figures (label unit): index.json reading, the statistics and check rules against hand
// values, the CSV tables of every panel, skipped figures, and the command line end to end.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>

#include "figures/analysis/csv_table.hpp"
#include "figures/panels/figure.hpp"
#include "figures/panels/helpers.hpp"
#include "synthetic.hpp"

namespace fs = std::filesystem;
namespace fg = cgcm::figures;

namespace {
fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(CGCM_TEST_OUT) / ("figunit_" + name);
  fs::remove_all(d);
  return d;
}
const fs::path& shared_index() {  // one synthetic profile for the tests below
  // one folder per process: ctest -j runs the tests of this file in parallel processes
  static const fs::path idx = cgcm::test::write_synthetic_index(
      scratch("shared_" + std::to_string(::getpid())) / "in", cgcm::test::paper_runs(), {});
  return idx;
}
std::string slurp(const fs::path& f) {
  std::ifstream is(f);
  std::stringstream ss;
  ss << is.rdbuf();
  return ss.str();
}
}  // namespace

TEST(FiguresStats, WeightedMeanByHand) {
  // weights 1/0.25 = 4 and 1/1 = 1: (4*1 + 1*3)/5 = 1.4, se 1/sqrt(5)
  const auto m = fg::weighted_mean({1.0, 3.0}, {0.5, 1.0});
  EXPECT_NEAR(m.value, 1.4, 1e-12);
  EXPECT_NEAR(m.se, 1.0 / std::sqrt(5.0), 1e-12);
  EXPECT_TRUE(m.weighted);
  // a missing se: plain mean 2, se = sqrt(2)/sqrt(2) = 1
  const auto u = fg::weighted_mean({1.0, 3.0}, {0.5, fg::nan});
  EXPECT_NEAR(u.value, 2.0, 1e-12);
  EXPECT_NEAR(u.se, 1.0, 1e-12);
}

TEST(FiguresStats, LogSlopeOfAPowerLaw) {
  std::vector<double> x, y, se;
  for (int i = 0; i < 6; ++i) {
    x.push_back(std::pow(10.0, 0.3 * i));
    y.push_back(2.0 * std::pow(x.back(), 1.5));
    se.push_back(0.01 * y.back());
  }
  const auto f = fg::log_slope(x, y, se);
  EXPECT_NEAR(f.slope, 1.5, 1e-12);
  EXPECT_NEAR(f.decades, 1.5, 1e-12);
  const auto c = fg::slope_check("t", "s", "claim", x, y, se, 1.5, 0.1, "why");
  EXPECT_EQ(c.status, fg::Status::pass);
  EXPECT_EQ(fg::slope_check("t", "s", "claim", x, y, se, 1.0, 0.1, "why").status, fg::Status::fail);
  // two points: never a vacuous pass
  const auto n = fg::slope_check("t", "s", "claim", {1.0, 10.0}, {1.0, 10.0}, {0.01, 0.1}, 1.0, 0.1, "why");
  EXPECT_EQ(n.status, fg::Status::not_enough_data);
  EXPECT_TRUE(n.detail.ends_with(fg::kNeedsMoreData)) << n.detail;  // run_figures says what data
}

TEST(FiguresStats, CollapseAndSignRules) {
  std::vector<fg::RatioGroup> g{{"a", {1.05}, {0.02}, fg::nan, {10}},
                                {"b", {0.95}, {0.02}, fg::nan, {10}},
                                {"c", {1.0}, {0.5}, fg::nan, {10}}};
  // c is uninformative (se 0.5 > tol 0.1): only 2 groups remain
  EXPECT_EQ(fg::collapse_check("t", "c", "", g, 0.1, "", 3).status, fg::Status::not_enough_data);
  EXPECT_EQ(fg::collapse_check("t", "c", "", g, 0.1, "", 2).status, fg::Status::pass);
  g[0].r[0] = 1.3;  // |0.3| - 2*0.02 = 0.26 > 0.1
  EXPECT_EQ(fg::collapse_check("t", "c", "", g, 0.1, "", 2).status, fg::Status::fail);
  fg::Mean m;
  m.value = 1.0, m.se = 0.2, m.n = 5;
  EXPECT_EQ(fg::sign_check("t", "s", "", m, +1, "").status, fg::Status::pass);
  EXPECT_EQ(fg::sign_check("t", "s", "", m, -1, "").status, fg::Status::fail);
  m.se = 0.5;  // 1.0 < 3 * 0.5
  EXPECT_EQ(fg::sign_check("t", "s", "", m, +1, "").status, fg::Status::fail);
}

TEST(FiguresIndex, ReadsCasesAndResolvesRelativePaths) {
  const auto idx = fg::load_index(shared_index());
  ASSERT_EQ(idx.runs.size(), 7u);
  const auto& r = idx.runs[1];
  EXPECT_EQ(r.name, "Fr65_phi0.1");
  EXPECT_NEAR(r.c.Fr_p, 65.0, 1e-9);
  ASSERT_EQ(r.analysis.size(), 3u);
  EXPECT_TRUE(fs::exists(r.analysis[0].dir / "pressure.csv"));
  EXPECT_EQ(r.analysis[0].dir.parent_path().parent_path().parent_path(), shared_index().parent_path());
  EXPECT_NEAR(idx.runs[5].c.Bo, 961.4, 1.0);  // errata #18
  const fs::path bad = scratch("bad") / "index.json";
  fs::create_directories(bad.parent_path());
  std::ofstream(bad) << R"({"runs": [{"name": "x", "case": {"Fr_p": 65}}]})";
  EXPECT_THROW((void)fg::load_index(bad), std::runtime_error);
}

TEST(FiguresOutput, EveryPanelHasItsTableWithSeColumns) {
  const fs::path out = scratch("all") / "out";
  fg::Options opt;
  opt.check = true;
  opt.png = false;
  const auto s = fg::run_figures(shared_index(), out, opt);
  EXPECT_EQ(s.n_fail, 0u);
  for (const char* id : {"fig02", "fig03a", "fig03b", "fig05a", "fig05b", "fig06", "fig07a", "fig07b", "fig08", "fig09a",
                         "fig09b", "fig10a", "fig10b", "fig12a", "fig12b", "fig13", "fig14", "fig15a", "fig15b",
                         "fig15c", "fig16a", "fig16b", "fig17", "fig18", "fig19a", "fig19b", "fig20", "fig21"}) {
    ASSERT_TRUE(fs::exists(out / (std::string(id) + ".csv"))) << id;
    const auto t = cgcm::analysis::read_csv_table(out / (std::string(id) + ".csv"));
    EXPECT_EQ(t.columns.front().name, "series") << id;
    EXPECT_FALSE(t.rows.empty()) << id;
    EXPECT_NE(t.title.find("Fig."), std::string::npos) << id;
    bool source = false;
    for (const auto& m : t.meta) source = source || m.starts_with("source: run ");
    EXPECT_TRUE(source) << id;
    bool se = false;
    for (const auto& c : t.columns) se = se || c.name.ends_with("_se");
    if (std::string(id) != "fig21") {
      EXPECT_TRUE(se) << id;
    }
  }
  // fig03a: 5 phi bins x 20 T bins of pressure.csv, the scaling p/(rho_s v_t^2) by hand
  const auto a = cgcm::analysis::read_csv_table(out / "fig03a.csv");
  EXPECT_EQ(a.rows.size(), 100u);
  const auto p = cgcm::analysis::read_csv_table(shared_index().parent_path() / "analysis/Fr65_phi0.1/mesh3/pressure.csv");
  const double vt = std::sqrt(65.0 * 9.81 * 75e-6);
  bool found = false;
  for (std::size_t i = 0; i < p.rows.size(); ++i) {
    if (std::abs(fg::at(p, i, "phi") - 0.315) > 1e-9) continue;
    const double y = fg::at(p, i, "p") / (1500.0 * vt * vt);
    for (const auto& row : a.rows) found = found || std::abs(row[3] / y - 1) < 1e-8;
    break;
  }
  EXPECT_TRUE(found);
  // fig20: three meshes
  std::set<double> meshes;
  for (const auto& row : cgcm::analysis::read_csv_table(out / "fig20.csv").rows) meshes.insert(row[1]);
  EXPECT_EQ(meshes, (std::set<double>{3.0, 4.0, 5.0}));
  // fig21: kept and dropped bins, count per snapshot = count / 10
  const auto m21 = cgcm::analysis::read_csv_table(out / "fig21.csv");
  std::size_t kept = 0, dropped = 0;
  for (const auto& row : m21.rows) {
    (row[7] > 0.5 ? kept : dropped) += 1;
    EXPECT_NEAR(row[5], row[6] / 10.0, 1e-12);
  }
  EXPECT_EQ(kept, 16u * 20u);
  EXPECT_EQ(dropped, 5u);
  // checks.csv
  const std::string checks = slurp(out / "checks.csv");
  EXPECT_NE(checks.find("figure,name,status,statistic,threshold,claim,tolerance,detail"), std::string::npos);
  EXPECT_NE(checks.find("fig03b,H_eq3.5,pass"), std::string::npos);
  // renderings: no .vti fields in the synthetic tables, so figs. 4 and 11 are skipped
  bool fig04 = false;
  for (const auto& k : s.skipped) fig04 = fig04 || k.starts_with("fig04: skipped: needs runs with");
  EXPECT_TRUE(fig04);
}

TEST(FiguresOutput, AbsentRunsAreSkippedNotErrors) {
  const fs::path d = scratch("few");
  auto runs = cgcm::test::paper_runs();
  runs.resize(1);  // Fr 799 only
  const auto idx = cgcm::test::write_synthetic_index(d / "in", runs, {});
  fg::Options opt;
  opt.check = true;
  opt.png = false;
  opt.only = {2, 3, 12};
  const auto s = fg::run_figures(idx, d / "out", opt);
  EXPECT_EQ(s.n_fail, 0u);
  EXPECT_TRUE(fs::exists(d / "out/fig02.csv"));
  EXPECT_FALSE(fs::exists(d / "out/fig03a.csv"));
  std::set<std::string> sk;
  for (const auto& k : s.skipped) sk.insert(k.substr(0, k.find(':')));
  EXPECT_TRUE(sk.count("fig03a"));
  EXPECT_TRUE(sk.count("fig12a"));
  EXPECT_FALSE(sk.count("fig02"));
  for (const auto& k : s.skipped) EXPECT_NE(k.find("skipped: needs runs with"), std::string::npos) << k;
  // A check without data names what is missing: a case not in the profile, or more samples of
  // the runs it used (with the bigger box that gives them); never the bare placeholder.
  for (const auto& c : s.checks) {
    if (c.status != fg::Status::not_enough_data) continue;
    EXPECT_FALSE(c.detail.ends_with(fg::kNeedsMoreData)) << c.figure << "/" << c.name << ": " << c.detail;
    EXPECT_NE(c.detail.find(" (this figure's data: "), std::string::npos) << c.figure << "/" << c.name << ": " << c.detail;
  }
}

TEST(FiguresOutput, NotEnoughDataNamesTheMissingCaseAndTheBiggerBox) {
  const fs::path d = scratch("note");
  auto runs = cgcm::test::paper_runs();
  runs.resize(1);  // Fr 799, <phi> = 0.1
  fg::Index index = fg::load_index(cgcm::test::write_synthetic_index(d / "in", runs, {}));
  const std::string name = index.runs.front().name;
  for (const auto& [profile, bigger] : std::vector<std::pair<std::string, std::string>>{
           {"quick", "the workstation profile's larger box or more snapshots"},
           {"workstation", "the paper profile's larger box or more snapshots"},
           {"paper", ": more snapshots"}}) {
    index.profile = profile;
    const fg::Context ctx(index);
    ctx.begin_figure();
    EXPECT_EQ(ctx.more_data_note(), std::string(fg::kNeedsMoreData));  // nothing selected yet
    fg::Selector present, absent;
    present.Fr_p = 799.0;
    absent.Fr_p = 65.0;
    absent.Bo = 960.0;
    (void)ctx.select(present);
    (void)ctx.select(absent);
    (void)ctx.select(present);  // each selector once
    const std::string note = ctx.more_data_note();
    EXPECT_EQ(note, " (this figure's data: no run with " + absent.describe() + " in this profile; too few samples from " +
                        name + ": " + (profile == "paper" ? "more snapshots" : bigger) + " would give more)")
        << note;
    ctx.begin_figure();
    EXPECT_EQ(ctx.more_data_note(), std::string(fg::kNeedsMoreData));
  }
}

TEST(FiguresOutput, GnuplotScriptAndPng) {
  const fs::path out = scratch("png") / "out";
  fg::Options opt;
  opt.only = {3};
  const auto s = fg::run_figures(shared_index(), out, opt);
  ASSERT_TRUE(fs::exists(out / "fig03a.gp"));
  const std::string gp = slurp(out / "fig03a.gp");
  EXPECT_NE(gp.find("set logscale x"), std::string::npos);
  EXPECT_NE(gp.find("set logscale y"), std::string::npos);
  EXPECT_NE(gp.find("'slope 1'"), std::string::npos);
  EXPECT_NE(gp.find("dt 2"), std::string::npos);  // dashed
  EXPECT_NE(gp.find("'phi = 0.105'"), std::string::npos);
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(out / "fig03a.png"));
    EXPECT_GT(fs::file_size(out / "fig03a.png"), 5000u);
  }
}

TEST(FiguresCli, ExitStatusFollowsTheChecks) {
  const fs::path d = scratch("cli");
  const std::string exe = CGCM_EXE;
  const std::string ok = exe + " figures " + shared_index().string() + " --out " + (d / "ok").string() +
                         " --only 3,5 --check --no-png > " + (d / "ok.log").string() + " 2>&1";
  fs::create_directories(d);
  EXPECT_EQ(std::system(ok.c_str()), 0);
  EXPECT_NE(slurp(d / "ok.log").find("checks:"), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "ok/checks.csv"));
  cgcm::test::SynthOptions wrong;
  wrong.wrong.ideal_gas_pressure = true;
  const auto bad = cgcm::test::write_synthetic_index(d / "bad_in", cgcm::test::paper_runs(), wrong);
  const std::string fail = exe + " figures " + bad.string() + " --out " + (d / "bad").string() +
                           " --only 3 --check --no-png > " + (d / "bad.log").string() + " 2>&1";
  const int rc = std::system(fail.c_str());
  EXPECT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 1);
  EXPECT_NE(slurp(d / "bad.log").find("fail"), std::string::npos);
  // without --check the figures are written and the status is 0
  const std::string nocheck = exe + " figures " + bad.string() + " --out " + (d / "nc").string() + " --only 3 --no-png > /dev/null";
  EXPECT_EQ(std::system(nocheck.c_str()), 0);
  // a missing index is a usage error
  const std::string missing = exe + " figures " + (d / "nope.json").string() + " --out " + (d / "x").string() + " > /dev/null 2>&1";
  const int rm = std::system(missing.c_str());
  EXPECT_NE(WEXITSTATUS(rm), 0);
}
