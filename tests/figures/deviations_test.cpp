// cgcm figures --expect-deviations: a listed check that fails is an expected deviation (the
// run passes), an unlisted failure or a listed check that passes fails the run (strict), and
// a listed name no check carries is reported.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "solver/app/figures_command.hpp"

using namespace cgcm;

namespace {
figures::Check check(const std::string& fig, const std::string& name, figures::Status st) {
  figures::Check c{fig, name, "claim", "rule"};
  c.status = st;
  c.detail = "detail";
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
  const auto expected = app::read_expected_deviations(f.string());
  ASSERT_EQ(expected.size(), 2u);
  EXPECT_EQ(expected.at("fig20/trend_with_mesh"), "small box: see README");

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
