// Figure-tolerance checks (label `figure`): on synthetic tables from the correct closures every
// check the data can decide passes; on tables from a wrong closure the check of that claim fails.
#include <gtest/gtest.h>

#include <map>
#include <string>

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
