// collapse_check's group mean (label unit): count-weighted over the T bins (issue 16 section 2),
// each bin by its number of cell samples, by hand; where 1/se^2 weights and count weights
// decide a group differently, in both directions; the 1/se^2 fallback for groups without
// counts, stated in the tolerance text; the div-bin counts behind the fitted tables.
#include <gtest/gtest.h>

#include <cmath>

#include "figures/panels/helpers.hpp"

namespace fg = cgcm::figures;

TEST(CountWeighting, MeanAndSeByHand) {
  // w = 1, 2, 1: (1*1 + 2*2 + 1*4)/4 = 2.25; se = sqrt(1^2 0.1^2 + 2^2 0.2^2 + 1^2 0.4^2)/4
  // = sqrt(0.01 + 0.16 + 0.16)/4 = sqrt(0.33)/4. Left out: a NaN value, a NaN se, a zero and
  // a NaN weight (each would move the mean far from 2.25).
  const std::vector<double> v{1.0, 2.0, 4.0, fg::nan, 50.0, 60.0, 70.0};
  const std::vector<double> se{0.1, 0.2, 0.4, 0.1, fg::nan, 0.1, 0.1};
  const std::vector<double> w{1.0, 2.0, 1.0, 100.0, 100.0, 0.0, fg::nan};
  const fg::Mean m = fg::count_weighted_mean(v, se, w);
  EXPECT_EQ(m.n, 3u);
  EXPECT_TRUE(m.weighted);
  EXPECT_NEAR(m.value, 2.25, 1e-12);
  EXPECT_NEAR(m.se, std::sqrt(0.33) / 4.0, 1e-12);
  // 1/se^2 weights 100, 25, 6.25 on the same three bins: (100 + 50 + 25)/131.25 = 4/3
  const fg::Mean iv = fg::weighted_mean({1.0, 2.0, 4.0}, {0.1, 0.2, 0.4});
  EXPECT_NEAR(iv.value, 4.0 / 3.0, 1e-12);
  // one bin: its value and se; no usable bin: n = 0, NaN
  const fg::Mean one = fg::count_weighted_mean({0.7}, {0.03}, {12.0});
  EXPECT_NEAR(one.value, 0.7, 1e-15);
  EXPECT_NEAR(one.se, 0.03, 1e-15);
  const fg::Mean none = fg::count_weighted_mean({fg::nan}, {0.1}, {5.0});
  EXPECT_EQ(none.n, 0u);
  EXPECT_TRUE(std::isnan(none.value));
}

TEST(CountWeighting, HasCounts) {
  fg::RatioGroup g{"g", {1.0, fg::nan}, {0.1, 0.1}, 0.3, {10.0, fg::nan}};
  EXPECT_TRUE(fg::has_counts(g));  // the NaN ratio needs no count
  g.count[0] = fg::nan;
  EXPECT_FALSE(fg::has_counts(g));
  g.count = {};
  EXPECT_FALSE(fg::has_counts(g));
  g.count = {0.0, 1.0};
  EXPECT_FALSE(fg::has_counts(g));
}

// A group of three well-sampled T bins near 1 (400 cells, se 0.05) and one bin of 20 cells far
// from 1 whose near-constant value has a tiny se (0.005), as a contact-free cool cluster:
// 1/se^2 weights give that bin 40000 / 41200 of the weight, so the mean follows it,
// (400 (1.02 + 0.98 + 1.01) + 40000 * 0.5)/41200 = 0.5147 +- 1/sqrt(41200) = 0.0049: fails.
// Counts give it 20 / 1220: (400 * 3.01 + 20 * 0.5)/1220 = 0.99508, se = sqrt(3 * 400^2 0.05^2 +
// 20^2 0.005^2)/1220 = 0.028394: passes.
TEST(CountWeighting, CollapseFollowsTheCellsNotTheTightestBin) {
  const fg::RatioGroup cool{
      "run phi 0.193", {1.02, 0.98, 1.01, 0.5}, {0.05, 0.05, 0.05, 0.005}, 0.193, {400.0, 400.0, 400.0, 20.0}};
  const fg::Check c = fg::collapse_check("t", "c", "claim", {cool}, 0.1, "why", 1);
  EXPECT_EQ(c.status, fg::Status::pass) << c.detail;
  ASSERT_EQ(c.groups.size(), 1u);
  EXPECT_NEAR(c.groups[0].value, 1214.0 / 1220.0, 1e-12);
  EXPECT_NEAR(c.groups[0].se, std::sqrt(3 * 400.0 * 400.0 * 0.0025 + 400.0 * 0.000025) / 1220.0, 1e-12);
  EXPECT_EQ(c.groups[0].outcome, fg::GroupResult::Outcome::pass);
  EXPECT_NE(c.tolerance.find("count-weighted mean over T bins"), std::string::npos) << c.tolerance;
  EXPECT_EQ(c.tolerance.find("1/se^2"), std::string::npos) << c.tolerance;

  // The same bins without counts: the 1/se^2 fallback follows the cool bin and fails, and the
  // tolerance says that no counts were given.
  fg::RatioGroup bare = cool;
  bare.count.clear();
  const fg::Check b = fg::collapse_check("t", "c", "claim", {bare}, 0.1, "why", 1);
  EXPECT_EQ(b.status, fg::Status::fail) << b.detail;
  EXPECT_NEAR(b.groups[0].value, (400.0 * 3.01 + 40000.0 * 0.5) / 41200.0, 1e-12);
  EXPECT_NEAR(b.groups[0].se, 1.0 / std::sqrt(41200.0), 1e-12);
  EXPECT_NE(b.tolerance.find("1/se^2-weighted mean over T bins: the tables give no cell counts"), std::string::npos)
      << b.tolerance;
  // One group of two without counts: the tolerance names how many fell back.
  const fg::Check mixed = fg::collapse_check("t", "c", "claim", {cool, bare}, 0.1, "why", 1);
  EXPECT_NE(mixed.tolerance.find("1/se^2-weighted for the 1 of 2 groups without cell counts"), std::string::npos)
      << mixed.tolerance;
  EXPECT_EQ(mixed.status, fg::Status::fail);  // the bare group still fails
}

// The other direction: most cells sit in a bin far from 1 (1000 cells at 1.5, se 0.05) and three
// sparse bins near 1 have tiny se (20 cells each, se 0.01). 1/se^2: (3 * 10000 + 400 * 1.5)/30400
// = 1.00658 +- 0.00574, a pass that ignores where the cells are; counts: (60 + 1500)/1060 =
// 1.47170, se = sqrt(3 * 20^2 0.01^2 + 1000^2 0.05^2)/1060 = 0.047171: |r - 1| - 2 se = 0.377 >
// 0.1, fails.
TEST(CountWeighting, CollapseFailsWhereMostCellsDeviate) {
  const fg::RatioGroup g{
      "run phi 0.3", {1.0, 1.0, 1.0, 1.5}, {0.01, 0.01, 0.01, 0.05}, 0.3, {20.0, 20.0, 20.0, 1000.0}};
  const fg::Check c = fg::collapse_check("t", "c", "claim", {g}, 0.1, "why", 1);
  EXPECT_EQ(c.status, fg::Status::fail) << c.detail;
  EXPECT_NEAR(c.groups[0].value, 1560.0 / 1060.0, 1e-12);
  EXPECT_NEAR(c.groups[0].se, std::sqrt(3 * 400.0 * 1e-4 + 1e6 * 0.0025) / 1060.0, 1e-12);
  EXPECT_EQ(c.groups[0].outcome, fg::GroupResult::Outcome::fail);
  EXPECT_NE(c.detail.find("run phi 0.3 (1.472 +- 0.047)"), std::string::npos) << c.detail;
  fg::RatioGroup bare = g;
  bare.count.clear();
  EXPECT_EQ(fg::collapse_check("t", "c", "claim", {bare}, 0.1, "why", 1).status, fg::Status::pass);
  // The se rule is unchanged: a count-weighted se above tol leaves the group out.
  fg::RatioGroup noisy = g;
  noisy.se[3] = 0.2;  // se = sqrt(0.12 + 1e6 * 0.04)/1060 = 0.18868 > 0.1
  const fg::Check n = fg::collapse_check("t", "c", "claim", {noisy}, 0.1, "why", 1);
  EXPECT_EQ(n.status, fg::Status::not_enough_data) << n.detail;
  EXPECT_EQ(n.groups[0].outcome, fg::GroupResult::Outcome::uninformative);
  // ... unless it lies beyond tol + 2 se of 1: a significant deviation is tested whatever its
  // se (a dense slug's bins: 9.04 +- 0.35 against tol 0.15 must fail, not be left out).
  const fg::RatioGroup far{"slug phi 0.56", {9.0, 9.1}, {0.5, 0.5}, 0.56, {100.0, 100.0}};
  const fg::Check f = fg::collapse_check("t", "c", "claim", {far}, 0.15, "why", 1);
  EXPECT_GT(f.groups[0].se, 0.15);
  EXPECT_EQ(f.groups[0].outcome, fg::GroupResult::Outcome::fail);
  EXPECT_EQ(f.status, fg::Status::fail) << f.detail;
}

// bulk_viscosity.csv and pte_balance.csv carry no count: their weights are the cells of the
// (phi, T) bin's div bins in bins_phi_T_div.csv, split as cgcm-analyze splits the fits.
TEST(CountWeighting, DivBinCountsPerBranch) {
  fg::CsvTable t;
  t.columns = {{"i_phi", "1"}, {"i_T", "1"}, {"div_u_s_lo", "1/s"}, {"div_u_s_hi", "1/s"}, {"count", "1"}};
  // compaction (hi <= 0): 50 + 60; [0, 10) holds div u_s = 0 (in neither branch); dilation
  // (lo > 0): 80 + 90
  t.rows = {{3, 2, -20, -10, 50}, {3, 2, -10, 0, 60}, {3, 2, 0, 10, 70},
            {3, 2, 10, 20, 80},   {3, 2, 20, 30, 90}, {4, 2, 0, 10, 5}};
  const auto dc = fg::div_counts(t);
  ASSERT_EQ(dc.size(), 2u);
  const fg::DivCounts& a = dc.at({3, 2});
  EXPECT_EQ(a.compaction, 110.0);
  EXPECT_EQ(a.dilation, 170.0);
  EXPECT_EQ(a.all, 350.0);
  EXPECT_EQ(dc.at({4, 2}).all, 5.0);
  EXPECT_EQ(dc.at({4, 2}).compaction, 0.0);
  EXPECT_EQ(dc.at({4, 2}).dilation, 0.0);
}
