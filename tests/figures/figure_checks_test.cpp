// Figure-tolerance checks (label `figure`): on synthetic tables from the correct closures every
// check the data can decide passes; on tables from a wrong closure the check of that claim fails.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "figures/analysis/csv_table.hpp"
#include "figures/panels/figure.hpp"
#include "synthetic.hpp"

namespace fs = std::filesystem;
using cgcm::figures::Status;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(CGCM_TEST_OUT) / ("figchk_" + name);
  fs::remove_all(d);
  return d;
}

std::map<std::string, Status> run_checks(const std::string& name, const cgcm::test::SynthOptions& o,
                                         std::vector<int> only = {}) {
  const fs::path d = scratch(name);
  const fs::path idx = cgcm::test::write_synthetic_index(d / "in", cgcm::test::paper_runs(), o);
  cgcm::figures::Options opt;
  opt.check = true;
  opt.png = false;
  opt.only = std::move(only);
  const auto s = cgcm::figures::run_figures(idx, d / "out", opt);
  std::map<std::string, Status> m;
  for (const auto& c : s.checks) {
    m[c.figure + "/" + c.name] = c.status;
    if (c.status != Status::pass) std::cout << c.figure << "/" << c.name << ": " << status_name(c.status) << ": " << c.detail << "\n";
  }
  return m;
}

}  // namespace

TEST(FigureChecks, CorrectClosuresPassEveryDecidableCheck) {
  const auto m = run_checks("correct", {});
  std::size_t pass = 0;
  for (const auto& [k, s] : m) {
    EXPECT_NE(s, Status::fail) << k;
    pass += s == Status::pass;
  }
  // The checks these tables are built to decide must have passed (not "not enough data").
  for (const char* k :
       {"fig02/linear_phi0.315", "fig02/linear_phi0.435", "fig03a/slope1_phi0.315", "fig03a/slope1_phi0.465",
        "fig03b/H_eq3.5", "fig05a/slope_half_phi0.315_compaction", "fig05a/slope_half_phi0.435_dilation",
        "fig05b/compaction_above_dilation", "fig05b/compaction_eq3.8", "fig05b/dilation_eq3.8", "fig06/low_T_slope",
        "fig06/high_T_slope", "fig06/u_slip_independent", "fig07a/mu_s_c_eq3.10", "fig07b/mu_s_g_eq3.12",
        "fig08/low_T_slope", "fig08/high_T_slope", "fig09a/J_MKT_eq3.15", "fig09b/J_g_eq3.22", "fig10a/J0_eq3.15",
        "fig10b/Ju_eq3.19", "fig12a/high_T_kinetic", "fig12a/low_T_rate_independent", "fig13/Z_falls_with_T",
        "fig13/Z_rises_with_phi_at_low_T", "fig14/negative_below_phi_a", "fig14/positive_at_high_phi",
        "fig14/eq3.26_3.27", "fig15a/mu_s_star", "fig15b/eq3.29", "fig15b/low_T_plateau", "fig16b/tau_y_eq3.31",
        "fig16a/weakened_by_agitation", "fig17/cohesive_pte_table2", "fig17/high_T_non_cohesive", "fig18/xx_equals_yy",
        "fig18/high_phi_within_20pct", "fig18/anisotropy_grows_as_phi_falls", "fig19a/pressure_drag_independent",
        "fig19b/mu_s_drag_independent", "fig20/trend_with_mesh", "fig21/used_bins_have_100_samples"}) {
    ASSERT_TRUE(m.count(k)) << k;
    EXPECT_EQ(m.at(k), Status::pass) << k;
  }
  EXPECT_GE(pass, 42u);
}

// Outside a check's domain the claim is not tested: "not applicable", with the reason. (a) The
// Bo* = 960 run made a static clump (snapshot_series.csv with <T> = 1e-9 v_t^2, Z = 4.3, as
// the quick profile's slug): its checks (figs. 12a, 13, 15b, 16, 17) are not applicable and
// say why with numbers, fig. 14 is still decided on the fluidized Bo* = 96 run. (b) Every bin
// of the non-cohesive pressure tables moved below phi = 0.1 (1-5 particles per 3 d cell):
// fig. 3(b) is not applicable, not a pass or a failure, whatever the values.
TEST(FigureChecks, OutsideTheDomainIsNotApplicable) {
  namespace an = cgcm::analysis;
  const fs::path d = scratch("not_applicable");
  const fs::path idx = cgcm::test::write_synthetic_index(d / "in", cgcm::test::paper_runs(), {});
  const cgcm::figures::Index index = cgcm::figures::load_index(idx);
  for (const auto& r : index.runs) {
    const fs::path dir = r.mesh(3.0)->dir;
    if (r.c.Bo > 500) {
      an::CsvTable t;
      t.title = "domain statistics per snapshot (a static clump)";
      t.columns = {{"run", "1"}, {"time", "s"}, {"analysed", "1"}, {"phi_mean", "1"}, {"T_mean", "m^2/s^2"}, {"Z_mean", "1"}};
      for (int i = 0; i < 10; ++i) t.rows.push_back({0, 0.01 * i, i >= 2 ? 1.0 : 0.0, 0.3, 1e-9 * r.c.v_t * r.c.v_t, 4.3});
      t.write(dir / "snapshot_series.csv");
    }
    if (r.c.Bo < 1 && fs::exists(dir / "pressure.csv")) {
      an::CsvTable t = an::read_csv_table(dir / "pressure.csv");
      for (auto& row : t.rows) row[t.column("phi")] /= 10.0;  // every bin moved to phi 0.01-0.06
      t.write(dir / "pressure.csv");
    }
  }
  cgcm::figures::Options opt;
  opt.check = true;
  opt.png = false;
  opt.only = {3, 12, 13, 14, 15, 16, 17};
  const auto s = cgcm::figures::run_figures(idx, d / "out", opt);
  std::map<std::string, const cgcm::figures::Check*> m;
  for (const auto& c : s.checks) m[c.figure + "/" + c.name] = &c;
  for (const char* k : {"fig12a/high_T_kinetic", "fig12a/low_T_rate_independent", "fig13/Z_falls_with_T",
                        "fig13/Z_rises_with_phi_at_low_T", "fig15b/eq3.29", "fig15b/low_T_plateau",
                        "fig16b/tau_y_eq3.31", "fig16a/weakened_by_agitation", "fig17/cohesive_pte_table2",
                        "fig17/high_T_non_cohesive"}) {
    ASSERT_TRUE(m.count(k)) << k;
    EXPECT_EQ(m.at(k)->status, Status::not_applicable) << k << ": " << m.at(k)->detail;
    EXPECT_NE(m.at(k)->detail.find("static clump"), std::string::npos) << k;
    EXPECT_NE(m.at(k)->detail.find("sqrt(<T>) tau_st / d = 0.00"), std::string::npos) << m.at(k)->detail;
    EXPECT_NE(m.at(k)->domain.find("runs=fluidized"), std::string::npos) << k;
  }
  for (const char* k : {"fig12b/high_T_kinetic", "fig14/negative_below_phi_a", "fig14/positive_at_high_phi",
                        "fig14/eq3.26_3.27", "fig15c/eq3.29"}) {  // Bo* = 96 is fluidized
    ASSERT_TRUE(m.count(k)) << k;
    EXPECT_EQ(m.at(k)->status, Status::pass) << k << ": " << m.at(k)->detail;
  }
  ASSERT_TRUE(m.count("fig03b/H_eq3.5"));
  const auto& h = *m.at("fig03b/H_eq3.5");
  EXPECT_EQ(h.status, Status::not_applicable) << h.detail;
  EXPECT_NE(h.detail.find("outside 0.1 <= phi <= 0.6"), std::string::npos) << h.detail;
  EXPECT_EQ(h.domain, "phi=0.1:0.6;runs=suspension(layer_phi<0.55)");
  ASSERT_FALSE(h.groups.empty());
  for (const auto& g : h.groups) EXPECT_EQ(g.outcome, cgcm::figures::GroupResult::Outcome::outside_domain) << g.label;
  EXPECT_GE(s.n_not_applicable, 11u);
  EXPECT_EQ(s.n_fail, 0u);
}

// A slug (a packed plug spanning the box: the densest horizontal layer's phi >= 0.55 in
// snapshot_series.csv) is not the paper's suspension. (a) Fr65_phi0.3 as a slug whose every
// table is wrong (p 5x the model): fig. 3(b)'s groups of that run lie outside the domain and
// the check passes on the other runs; a layer phi of 0.49 (a suspension) makes the same
// tables fail it. (b) The cohesive Bo* = 96 run as a slug beside the static Bo* = 960 clump:
// fig. 14's checks are not applicable and say "slug" with the layer phi.
TEST(FigureChecks, ASlugIsOutsideTheDomain) {
  namespace an = cgcm::analysis;
  for (const double layer : {0.60, 0.49}) {
    const fs::path d = scratch(layer > 0.55 ? "slug" : "suspension");
    const fs::path idx = cgcm::test::write_synthetic_index(d / "in", cgcm::test::paper_runs(), {});
    const cgcm::figures::Index index = cgcm::figures::load_index(idx);
    for (const auto& r : index.runs) {
      const fs::path dir = r.mesh(3.0)->dir;
      auto series = [&](double T, double Z) {
        an::CsvTable t;
        t.title = "domain statistics per snapshot";
        t.columns = {{"run", "1"},     {"time", "s"},   {"analysed", "1"},      {"phi_mean", "1"},
                     {"T_mean", "m^2/s^2"}, {"Z_mean", "1"}, {"phi_layer_max", "1"}, {"layer_share", "1"}};
        for (int i = 0; i < 10; ++i)
          t.rows.push_back({0, 0.01 * i, i >= 2 ? 1.0 : 0.0, 0.3, T, Z, i >= 2 ? layer : 0.3, i >= 2 ? 0.85 : 0.2});
        t.write(dir / "snapshot_series.csv");
      };
      if (r.name == "Fr65_phi0.3") {
        series(1e-3 * r.c.v_t * r.c.v_t, 2.1);
        an::CsvTable t = an::read_csv_table(dir / "pressure.csv");
        for (auto& row : t.rows) row[t.column("p_over_rho_s_T")] *= 5.0;
        t.write(dir / "pressure.csv");
      }
      if (r.name == "Bo96_phi0.3") series(1e-3 * r.c.v_t * r.c.v_t, 3.5);
      if (r.name == "Bo960_phi0.3") series(1e-9 * r.c.v_t * r.c.v_t, 4.3);
    }
    cgcm::figures::Options opt;
    opt.check = true;
    opt.png = false;
    opt.only = {3, 14};
    const auto s = cgcm::figures::run_figures(idx, d / "out", opt);
    std::map<std::string, const cgcm::figures::Check*> m;
    for (const auto& c : s.checks) m[c.figure + "/" + c.name] = &c;
    ASSERT_TRUE(m.count("fig03b/H_eq3.5"));
    const auto& h = *m.at("fig03b/H_eq3.5");
    if (layer > 0.55) {
      EXPECT_EQ(h.status, Status::pass) << h.detail;
      EXPECT_NE(h.detail.find("groups of slug runs left out (Fr65_phi0.3:"), std::string::npos) << h.detail;
      std::size_t slug_groups = 0;
      for (const auto& g : h.groups)
        if (g.label.rfind("Fr65_phi0.3 ", 0) == 0) {
          ++slug_groups;
          EXPECT_EQ(g.outcome, cgcm::figures::GroupResult::Outcome::outside_domain) << g.label;
        }
      EXPECT_GE(slug_groups, 3u);
      for (const char* k : {"fig14/negative_below_phi_a", "fig14/positive_at_high_phi"}) {
        ASSERT_TRUE(m.count(k)) << k;
        EXPECT_EQ(m.at(k)->status, Status::not_applicable) << k << ": " << m.at(k)->detail;
        EXPECT_NE(m.at(k)->detail.find("Bo96_phi0.3: "), std::string::npos) << m.at(k)->detail;
        EXPECT_NE(m.at(k)->detail.find("densest horizontal layer phi 0.6 (median), >= 0.55: a slug"), std::string::npos)
            << m.at(k)->detail;
      }
    } else {
      EXPECT_EQ(h.status, Status::fail) << h.detail;
      EXPECT_EQ(h.detail.find("slug runs"), std::string::npos) << h.detail;
    }
  }
}

struct WrongCase {
  const char* name;
  void (*set)(cgcm::test::Wrong&);
  std::vector<int> figs;
  std::vector<const char*> must_fail;
  friend void PrintTo(const WrongCase& w, std::ostream* os) { *os << w.name; }
};

class WrongClosure : public ::testing::TestWithParam<WrongCase> {};

TEST_P(WrongClosure, TheCheckOfThatClaimFails) {
  const WrongCase& w = GetParam();
  cgcm::test::SynthOptions o;
  w.set(o.wrong);
  const auto m = run_checks(w.name, o, w.figs);
  for (const char* k : w.must_fail) {
    ASSERT_TRUE(m.count(k)) << k;
    EXPECT_EQ(m.at(k), Status::fail) << k;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Figures, WrongClosure,
    ::testing::Values(
        WrongCase{"ideal_gas", [](cgcm::test::Wrong& w) { w.ideal_gas_pressure = true; }, {3, 19, 12},
                  {"fig03b/H_eq3.5", "fig12a/high_T_kinetic"}},
        WrongCase{"mu_s_linear", [](cgcm::test::Wrong& w) { w.mu_s_linear_T = true; }, {6, 7},
                  {"fig06/high_T_slope", "fig07a/mu_s_c_eq3.10", "fig07b/mu_s_g_eq3.12"}},
        WrongCase{"mu_b_symmetric", [](cgcm::test::Wrong& w) { w.mu_b_symmetric = true; }, {5},
                  {"fig05b/compaction_above_dilation", "fig05b/compaction_eq3.8"}},
        WrongCase{"no_gravity_J", [](cgcm::test::Wrong& w) { w.no_gravity_regime_J = true; }, {8, 9},
                  {"fig08/low_T_slope", "fig09b/J_g_eq3.22"}},
        WrongCase{"curved_trace", [](cgcm::test::Wrong& w) { w.curved_trace = true; }, {2}, {"fig02/linear_phi0.315"}},
        WrongCase{"xx_ne_yy", [](cgcm::test::Wrong& w) { w.sigma_xx_ne_yy = true; }, {18}, {"fig18/xx_equals_yy"}},
        WrongCase{"no_mesh_trend", [](cgcm::test::Wrong& w) { w.no_mesh_trend = true; }, {20}, {"fig20/trend_with_mesh"}},
        WrongCase{"cohesive_sign", [](cgcm::test::Wrong& w) { w.cohesive_sign_flip = true; }, {14},
                  {"fig14/negative_below_phi_a", "fig14/positive_at_high_phi", "fig14/eq3.26_3.27"}},
        WrongCase{"yield_not_weakened", [](cgcm::test::Wrong& w) { w.yield_not_weakened = true; }, {16, 15},
                  {"fig16b/tau_y_eq3.31", "fig16a/weakened_by_agitation", "fig15b/eq3.29"}},
        WrongCase{"Z_rises", [](cgcm::test::Wrong& w) { w.Z_rises_with_T = true; }, {13}, {"fig13/Z_falls_with_T"}}),
    [](const auto& p) { return std::string(p.param.name); });
