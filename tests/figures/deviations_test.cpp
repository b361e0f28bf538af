// cgcm figures --expect-deviations: a listed check that fails is an expected deviation (the
// run passes), an unlisted failure or a listed check that passes fails the run (strict), and
// a listed name no check carries is reported.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "solver/app/figures_command.hpp"

using namespace cgcm;

namespace {
figures::Check check(const std::string& fig, const std::string& name, figures::Status st) {
  figures::Check c{fig, name, "claim", "rule"};
  c.status = st;
  c.detail = "detail";
  return c;
}
// The deviations listed by a file of this text, written to the test's output folder.
auto deviations_from(const std::string& file_name, const std::string& text) {
  const auto f = std::filesystem::path(CGCM_TEST_OUT) / file_name;
  std::ofstream(f) << text;
  return app::read_expected_deviations(f.string());
}
// A collapse check with these groups (value 1 +- 0.1 each), failing when one of them fails.
figures::Check collapse(const std::string& fig, const std::string& name,
                        const std::vector<std::pair<std::string, figures::GroupResult::Outcome>>& groups) {
  figures::Check c = check(fig, name, figures::Status::pass);
  for (const auto& [label, outcome] : groups) {
    c.groups.push_back({label, 1.0, 0.1, outcome});
    if (outcome == figures::GroupResult::Outcome::fail) c.status = figures::Status::fail;
  }
  return c;
}
}  // namespace

TEST(ExpectedDeviations, StrictVerdicts) {
  const auto f = std::filesystem::path(CGCM_TEST_OUT) / "deviations.csv";
  {
    std::ofstream os(f);
    os << "# known deviations\nfigure,name,reason\nfig20,trend_with_mesh,small box: see README\n"
       << "fig09a,J_MKT_eq3.15,\"production above eq. (3.15), with a comma\"\n";
  }
  const auto expected = app::read_expected_deviations(f.string());  // the older format, no group column
  ASSERT_EQ(expected.size(), 2u);
  EXPECT_EQ(expected[0].key(), "fig20/trend_with_mesh");
  EXPECT_EQ(expected[0].reason, "small box: see README");
  EXPECT_EQ(expected[1].reason, "production above eq. (3.15), with a comma");
  EXPECT_TRUE(expected[1].group.empty());

  figures::Summary s;
  s.checks = {check("fig20", "trend_with_mesh", figures::Status::fail),
              check("fig09a", "J_MKT_eq3.15", figures::Status::fail),
              check("fig03b", "H_eq3.5", figures::Status::pass)};
  auto v = app::judge_deviations(s, expected);
  EXPECT_TRUE(v.ok());
  EXPECT_EQ(v.expected_fail.size(), 2u);

  s.checks.push_back(check("fig05b", "compaction_above_dilation", figures::Status::fail));  // not listed
  v = app::judge_deviations(s, expected);
  EXPECT_FALSE(v.ok());
  EXPECT_EQ(v.unexpected_fail.size(), 1u);

  s.checks.pop_back();
  s.checks[0].status = figures::Status::pass;  // a deviation that went away: the list must be updated
  v = app::judge_deviations(s, expected);
  EXPECT_FALSE(v.ok());
  EXPECT_EQ(v.unexpected_pass.size(), 1u);

  s.checks[0].status = figures::Status::not_enough_data;
  v = app::judge_deviations(s, expected);
  EXPECT_TRUE(v.ok());
  EXPECT_EQ(v.untestable.size(), 1u);

  s.checks[0].status = figures::Status::not_applicable;  // outside the check's domain: cannot say either
  v = app::judge_deviations(s, expected);
  EXPECT_TRUE(v.ok());
  EXPECT_EQ(v.untestable.size(), 1u);

  s.checks.erase(s.checks.begin());  // listed but no such check
  v = app::judge_deviations(s, expected);
  EXPECT_FALSE(v.ok());
  EXPECT_EQ(v.unknown.size(), 1u);

  {
    std::ofstream os(f);
    os << "fig20 trend_with_mesh\n";
  }
  EXPECT_THROW((void)app::read_expected_deviations(f.string()), std::runtime_error);
}

// A deviation that names groups covers only those: an unlisted group that fails fails the
// run, a listed group that passes too (stale), and a listed group the check lacks is unknown.
TEST(ExpectedDeviations, NarrowedToGroups) {
  const auto f = std::filesystem::path(CGCM_TEST_OUT) / "deviations_groups.csv";
  {
    std::ofstream os(f);
    os << "# by group\nfigure,name,group,reason\n"
       << "fig03b,H_eq3.5,run1 phi 0.593,\"slug cell, enduring contacts\"\n"
       << "fig03b,H_eq3.5,\"run1 phi 0.563\",second slug cell\n"
       << "fig21,used_bins_have_100_samples,,by construction\n";
  }
  const auto expected = app::read_expected_deviations(f.string());
  ASSERT_EQ(expected.size(), 3u);
  EXPECT_EQ(expected[0].group, "run1 phi 0.593");
  EXPECT_EQ(expected[0].reason, "slug cell, enduring contacts");
  EXPECT_EQ(expected[1].group, "run1 phi 0.563");
  EXPECT_EQ(expected[1].key(), "fig03b/H_eq3.5 [run1 phi 0.563]");
  EXPECT_TRUE(expected[2].group.empty());

  using O = figures::GroupResult::Outcome;
  const auto h_collapse = [](const std::vector<std::pair<std::string, O>>& gs) { return collapse("fig03b", "H_eq3.5", gs); };
  figures::Summary s;
  s.checks = {h_collapse({{"run1 phi 0.105", O::pass}, {"run1 phi 0.563", O::fail}, {"run1 phi 0.593", O::fail}}),
              check("fig21", "used_bins_have_100_samples", figures::Status::fail)};
  auto v = app::judge_deviations(s, expected);
  EXPECT_TRUE(v.ok());
  EXPECT_EQ(v.expected_fail.size(), 3u);

  s.checks[0] = h_collapse({{"run1 phi 0.105", O::fail}, {"run1 phi 0.563", O::fail}, {"run1 phi 0.593", O::fail}});
  v = app::judge_deviations(s, expected);  // e.g. p wrong by a constant factor: the bins off the slug fail too
  EXPECT_FALSE(v.ok());
  ASSERT_EQ(v.unexpected_fail.size(), 1u);
  EXPECT_NE(v.unexpected_fail[0].find("run1 phi 0.105"), std::string::npos);

  s.checks[0] = h_collapse({{"run1 phi 0.105", O::pass}, {"run1 phi 0.563", O::pass}, {"run1 phi 0.593", O::fail}});
  v = app::judge_deviations(s, expected);  // one listed group agrees with the paper now: the list is stale
  EXPECT_FALSE(v.ok());
  EXPECT_EQ(v.unexpected_pass.size(), 1u);

  s.checks[0] = h_collapse({{"run1 phi 0.105", O::pass}, {"run1 phi 0.563", O::uninformative},
                          {"run1 phi 0.593", O::outside_domain}});
  v = app::judge_deviations(s, expected);  // cannot say here: neither passes nor fails
  EXPECT_TRUE(v.ok());
  EXPECT_EQ(v.untestable.size(), 2u);

  s.checks[0] = h_collapse({{"run1 phi 0.105", O::pass}, {"run1 phi 0.563", O::fail}});
  v = app::judge_deviations(s, expected);  // a listed group the check does not have
  EXPECT_FALSE(v.ok());
  EXPECT_EQ(v.unknown.size(), 1u);

  s.checks[0] = check("fig03b", "H_eq3.5", figures::Status::not_enough_data);  // no groups at all here
  v = app::judge_deviations(s, expected);
  EXPECT_TRUE(v.ok());
  EXPECT_EQ(v.untestable.size(), 2u);

  s.checks[0] = check("fig03b", "H_eq3.5", figures::Status::fail);  // fails, but not in a group: not covered
  v = app::judge_deviations(s, expected);
  EXPECT_FALSE(v.ok());

  {
    std::ofstream os(f);
    os << "figure,name,group,reason\nfig03b,H_eq3.5,,whole\nfig03b,H_eq3.5,run1 phi 0.593,and a group\n";
  }
  EXPECT_THROW((void)app::read_expected_deviations(f.string()), std::runtime_error);  // whole and by group
  {
    std::ofstream os(f);
    os << "figure,name,group,reason\nfig03b,H_eq3.5,g,a\nfig03b,H_eq3.5,g,b\n";
  }
  EXPECT_THROW((void)app::read_expected_deviations(f.string()), std::runtime_error);  // listed twice
}

// A group's phi label moves in the third digit with the realisation: a listed phi label
// names the group of the same run and rest within group_phi_tolerance (the nearest), never a
// neighbour a bin away, another run's or another component's, nor one named exactly already.
TEST(ExpectedDeviations, PhiLabelsWithinTolerance) {
  const auto expected = deviations_from("deviations_phi.csv",
                                        "figure,name,group,reason\n"
                                        "fig03b,H_eq3.5,run1 phi 0.593,slug cell\n"
                                        "fig03b,H_eq3.5,run1 phi 0.563,second slug cell\n"
                                        "fig18,high_phi_within_20pct,run1 phi 0.315 sigma_zz,plug\n");
  ASSERT_EQ(expected.size(), 3u);
  using O = figures::GroupResult::Outcome;
  figures::Summary s;
  s.checks = {collapse("fig03b", "H_eq3.5", {{"run1 phi 0.105", O::pass}, {"run1 phi 0.563", O::fail},
                                              {"run1 phi 0.589", O::fail}}),
              collapse("fig18", "high_phi_within_20pct", {{"run1 phi 0.318 sigma_xx", O::pass},
                                                          {"run1 phi 0.318 sigma_zz", O::fail}})};
  auto v = app::judge_deviations(s, expected);
  EXPECT_TRUE(v.ok());
  ASSERT_EQ(v.expected_fail.size(), 3u);
  EXPECT_NE(v.expected_fail[0].find("[run1 phi 0.593] (now run1 phi 0.589)"), std::string::npos) << v.expected_fail[0];
  EXPECT_EQ(v.expected_fail[1].find("(now"), std::string::npos) << v.expected_fail[1];  // named exactly
  EXPECT_NE(v.expected_fail[2].find("(now run1 phi 0.318 sigma_zz)"), std::string::npos) << v.expected_fail[2];

  s.checks[0] = collapse("fig03b", "H_eq3.5", {{"run1 phi 0.563", O::fail}, {"run1 phi 0.610", O::fail}});
  v = app::judge_deviations(s, expected);  // 0.017 away: a neighbour, not the listed group
  EXPECT_FALSE(v.ok());
  EXPECT_EQ(v.unknown.size(), 1u);
  EXPECT_EQ(v.unexpected_fail.size(), 1u);

  s.checks[0] = collapse("fig03b", "H_eq3.5", {{"run1 phi 0.563", O::fail}, {"run2 phi 0.593", O::fail}});
  v = app::judge_deviations(s, expected);  // another run's group
  EXPECT_FALSE(v.ok());
  EXPECT_EQ(v.unknown.size(), 1u);

  s.checks[0] = collapse("fig03b", "H_eq3.5", {{"run1 phi 0.563", O::fail}, {"run1 phi 0.589", O::fail}});
  s.checks[1] = collapse("fig18", "high_phi_within_20pct", {{"run1 phi 0.318 sigma_xx", O::fail}});
  v = app::judge_deviations(s, expected);  // another component's group
  EXPECT_FALSE(v.ok());
  EXPECT_EQ(v.unknown.size(), 1u);
  EXPECT_EQ(v.unexpected_fail.size(), 1u);

  const auto two = deviations_from("deviations_phi2.csv", "figure,name,group,reason\nfig03b,H_eq3.5,run1 phi 0.590,a\n"
                                                          "fig03b,H_eq3.5,run1 phi 0.595,b\n");
  s.checks = {collapse("fig03b", "H_eq3.5", {{"run1 phi 0.592", O::fail}})};
  v = app::judge_deviations(s, two);  // one group cannot stand for two rows
  EXPECT_FALSE(v.ok());
  EXPECT_EQ(v.expected_fail.size(), 1u);
  EXPECT_EQ(v.unknown.size(), 1u);

  s.checks = {collapse("fig03b", "H_eq3.5", {{"run1 phi 0.595", O::fail}, {"run1 phi 0.592", O::fail}})};
  v = app::judge_deviations(s, two);  // the exact label first, the other row takes the one left
  EXPECT_TRUE(v.ok());
  EXPECT_EQ(v.expected_fail.size(), 2u);
}

TEST(ExpectedDeviations, SummaryCountsNotApplicable) {
  figures::Summary s;
  s.checks = {check("fig14", "eq3.26_3.27", figures::Status::not_applicable)};
  s.n_not_applicable = 1;
  const std::string t = app::figures_summary_text(s, true);
  EXPECT_NE(t.find("  not applicable   fig14"), std::string::npos) << t;
  EXPECT_NE(t.find("0 not enough data, 1 not applicable"), std::string::npos);
}
