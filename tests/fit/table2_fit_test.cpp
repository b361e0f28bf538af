// fit_table2 on synthetic binned tables generated from the closures with known coefficients
// (tests/fit/synthetic.hpp): recovery within the 95 % CI, sensible CI widths, large chi2/dof
// for a wrong model, "not determined" with a reason, skipped rows.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "figures/fit/table2_fits.hpp"
#include "tests/fit/synthetic.hpp"

namespace fs = std::filesystem;
using namespace cgcm::fit;
using cgcm::fit::testing::Generator;
using cgcm::fit::testing::Perturbation;
using cgcm::fit::testing::SyntheticRun;
using cgcm::fit::testing::Truth;

namespace {

fs::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::path(CGCM_TEST_OUT) / "fit_data" / (std::string(info->test_suite_name()) + "_" + info->name());
  fs::remove_all(d);
  return d;
}

// Writes the runs (same perturbation for all) and fits them.
FitReport fit_synthetic(const fs::path& dir, const std::vector<SyntheticRun>& runs, unsigned seed = 1,
                        const Perturbation& pert = {}, double rel_se = 0.03, const Truth& truth = Truth{}) {
  Generator gen(truth, rel_se, seed);
  for (const auto& r : runs) gen.write_run(dir, r, pert);
  cgcm::fit::testing::write_index(dir, runs);
  return fit_table2(read_index(dir / "index.json"));
}

}  // namespace

// Every coefficient of Table 2 recovered from noisy synthetic data (3 % se, seed 1 — not
// chosen): the truth lies inside the family-wise 95 % interval of the 19 coefficients
// (Bonferroni: each 95 % CI widened from 1.96 to z = 3.01, i.e. per-coefficient level
// 1 - 0.05/19), the CI is narrow enough to be useful, and the published value, deliberately
// far from the truth, is outside it. The per-coefficient 95 % calibration itself is checked
// by the coverage test below.
TEST(Table2Fit, RecoversKnownCoefficientsWithinTheirConfidenceIntervals) {
  const fs::path dir = test_dir();
  const FitReport rep = fit_synthetic(dir, cgcm::fit::testing::standard_runs(true), 1);
  const Truth truth;
  ASSERT_EQ(rep.coefficients.size(), coefficient_names().size());
  EXPECT_EQ(rep.runs_non_cohesive, 2u);
  EXPECT_EQ(rep.runs_cohesive, 2u);
  // Relative CI half-width that counts as "sensible" (the f_phi polynomial coefficients are
  // strongly correlated with each other, so individually they are known less well).
  const std::map<std::string, double> max_rel_halfwidth = {
      {"f_phi_c3", 0.5}, {"f_phi_c2", 0.5}, {"f_phi_c1", 0.5}, {"f_phi_c0", 0.5}};
  for (const auto& c : rep.coefficients) {
    SCOPED_TRACE(c.name + ": " + c.reason + " | " + c.notes);
    ASSERT_TRUE(c.determined);
    const double t = truth.value(c.name);
    const double half = 0.5 * (c.ci_high - c.ci_low);
    EXPECT_GT(half, 0.0);
    constexpr double bonferroni = 3.01 / 1.96;  // family-wise 95 % over 19 coefficients
    EXPECT_LE(std::abs(c.value - t), bonferroni * half) << "value " << c.value << " +- " << c.se;
    const auto it = max_rel_halfwidth.find(c.name);
    EXPECT_LT(half, (it == max_rel_halfwidth.end() ? 0.1 : it->second) * std::abs(t));
    EXPECT_GT(c.bins, 10u);
    EXPECT_GE(c.runs, 1u);
    EXPECT_LT(c.chi2_dof, 1.5);
    EXPECT_GT(c.chi2_dof, 0.6);
  }
  // The truth is away from the published values: the published value falls outside the CI.
  for (const char* n : {"phi_c", "alpha_g0", "alpha_mub_com", "alpha_mub_dil", "alpha_mus_g", "alpha_0", "alpha_Jg",
                        "alpha_J0", "alpha_Ju", "alpha_coh1", "alpha_coh2", "phi_a", "alpha_w", "alpha_e", "alpha_coh3"}) {
    EXPECT_FALSE(rep.at(n).published_inside_ci()) << n;
  }
  // both regimes seen by both runs
  EXPECT_EQ(rep.at("alpha_mus_g").runs, 2u);
  EXPECT_EQ(rep.at("alpha_0").runs, 2u);
  EXPECT_EQ(rep.at("alpha_e").runs, 2u);
}

// Coverage of the 95 % intervals over independent noise realisations: for the linear and the
// two-branch fits the truth must be inside in about 95 % of the repeats (binomial, 60
// repeats: 3 sigma band 0.865..1).
TEST(Table2Fit, NinetyFivePercentIntervalsCoverTheTruthAtTheStatedRate) {
  const fs::path dir = test_dir();
  const Truth truth;
  const char* names[] = {"alpha_mub_com", "alpha_mub_dil", "alpha_mus_g", "alpha_0", "alpha_Jg", "alpha_J0"};
  std::map<std::string, int> inside;
  const int repeats = 60;
  SyntheticRun r;
  r.name = "small";
  r.phis = {0.105, 0.195, 0.315, 0.405, 0.465};
  r.n_T = 12;
  for (int k = 0; k < repeats; ++k) {
    const FitReport rep = fit_synthetic(dir, {r}, 1000u + static_cast<unsigned>(k));
    for (const char* n : names) {
      const auto& c = rep.at(n);
      ASSERT_TRUE(c.determined) << n << ": " << c.reason;
      if (c.ci_low <= truth.value(n) && truth.value(n) <= c.ci_high) ++inside[n];
    }
  }
  for (const char* n : names) {
    const double rate = static_cast<double>(inside[n]) / repeats;
    EXPECT_GE(rate, 0.865) << n;
  }
}

// Data generated with mu_b ~ T (the model has sqrt(T)): the bulk viscosity fit must show it.
TEST(Table2Fit, WrongTemperatureExponentGivesLargeChi2) {
  const fs::path dir = test_dir();
  Perturbation pert;
  pert.mu_b_T_exponent = 1.0;
  const FitReport rep = fit_synthetic(dir, cgcm::fit::testing::standard_runs(false), 1, pert);
  for (const char* n : {"alpha_mub_com", "alpha_mub_dil"}) {
    const auto& c = rep.at(n);
    ASSERT_TRUE(c.determined) << c.reason;
    EXPECT_GT(c.chi2_dof, 100.0) << n;
    EXPECT_TRUE(c.se_scaled) << n;
  }
  // the untouched fits stay consistent
  EXPECT_LT(rep.at("alpha_0").chi2_dof, 1.5);
}

// mu_s generated with g0 at phi_c = 0.58 while the pressure (and so the fitted phi_c) says
// 0.635: the shear viscosity fit cannot absorb it.
TEST(Table2Fit, ShearDataWithAFarOffJammingFractionGivesLargeChi2) {
  const fs::path dir = test_dir();
  Perturbation pert;
  pert.shear_phi_c = 0.58;
  SyntheticRun a;
  a.name = "only";
  a.phis = {0.045, 0.105, 0.195, 0.255, 0.315, 0.375, 0.405, 0.465, 0.525, 0.555};
  const FitReport rep = fit_synthetic(dir, {a}, 2, pert);
  EXPECT_NEAR(rep.at("phi_c").value, 0.635, 0.01);
  const auto& c = rep.at("alpha_0");
  ASSERT_TRUE(c.determined) << c.reason;
  EXPECT_GT(c.chi2_dof, 10.0);
}

// No cohesive run: every cohesive coefficient is "not determined", with the reason, and no number.
TEST(Table2Fit, NoCohesiveRunsLeavesCohesiveCoefficientsNotDetermined) {
  const fs::path dir = test_dir();
  const FitReport rep = fit_synthetic(dir, cgcm::fit::testing::standard_runs(false));
  for (const char* n : {"alpha_coh1", "alpha_coh2", "phi_a", "f_phi_c3", "f_phi_c2", "f_phi_c1", "f_phi_c0", "alpha_w",
                        "alpha_e", "alpha_coh3"}) {
    const auto& c = rep.at(n);
    EXPECT_FALSE(c.determined) << n;
    EXPECT_NE(c.reason.find("no cohesive run"), std::string::npos) << n << ": " << c.reason;
    EXPECT_TRUE(std::isnan(c.value)) << n;
    EXPECT_TRUE(std::isnan(c.ci_low)) << n;
    EXPECT_FALSE(c.published_inside_ci()) << n;
  }
  EXPECT_TRUE(rep.at("phi_c").determined);
}

// Two rows of bulk_viscosity.csv are not enough for a coefficient (3 bins at least).
TEST(Table2Fit, TooFewBinsIsNotDetermined) {
  const fs::path dir = test_dir();
  Perturbation pert;
  pert.bulk_rows = 1;  // one row per run, two runs
  const FitReport rep = fit_synthetic(dir, cgcm::fit::testing::standard_runs(false), 3, pert);
  const auto& c = rep.at("alpha_mub_com");
  EXPECT_FALSE(c.determined);
  EXPECT_NE(c.reason.find("too few bins: 2 usable, 3 needed"), std::string::npos) << c.reason;
  EXPECT_TRUE(std::isnan(c.value));
  EXPECT_EQ(c.bins, 2u);
}

// Only high-T shear bins: the gravitational coefficient cannot be determined; the
// collisional one still is.
TEST(Table2Fit, OneRegimeOnlyLeavesTheOtherBranchNotDetermined) {
  const fs::path dir = test_dir();
  Perturbation pert;
  pert.T_min_for_shear = 2e-3;  // above the crossover (T < 3e-4 for phi >= 0.195) at every phi
  SyntheticRun r;
  r.name = "dense";
  r.phis = {0.195, 0.255, 0.315, 0.375, 0.435, 0.495, 0.555};
  const FitReport rep = fit_synthetic(dir, {r}, 4, pert);
  const auto& g = rep.at("alpha_mus_g");
  EXPECT_FALSE(g.determined);
  EXPECT_NE(g.reason.find("low-T (gravitational) branch"), std::string::npos) << g.reason;
  const auto& c = rep.at("alpha_0");
  ASSERT_TRUE(c.determined) << c.reason;
  EXPECT_LE(c.ci_low, 2.4);
  EXPECT_GE(c.ci_high, 2.4);
}

// Rows with NaN, zero or negative se (with absurd values) are skipped and counted; the fits
// are exactly those of the clean tables.
TEST(Table2Fit, RowsWithNanOrNonPositiveSeAreSkippedAndCounted) {
  const fs::path clean_dir = test_dir() / "clean", bad_dir = test_dir() / "bad";
  const auto runs = cgcm::fit::testing::standard_runs(true);
  const FitReport clean = fit_synthetic(clean_dir, runs, 5);
  Perturbation pert;
  pert.bad_se_rows = 3;  // nan, 0, -1 in every table of every run
  const FitReport bad = fit_synthetic(bad_dir, runs, 5, pert);
  for (const auto& c : bad.coefficients) {
    SCOPED_TRACE(c.name);
    const auto& ref = clean.at(c.name);
    ASSERT_TRUE(c.determined) << c.reason;
    EXPECT_EQ(c.value, ref.value);
    EXPECT_EQ(c.se, ref.se);
    EXPECT_EQ(c.bins, ref.bins);
    EXPECT_EQ(c.skipped, ref.skipped + 6u);  // 3 rows x 2 runs of the kind
    EXPECT_NE(c.notes.find("with NaN/non-positive se"), std::string::npos) << c.notes;
  }
}

// At the published size of alpha_e (1e-7; here 2.2e-7) the capture temperature of e_coh lies
// ~100 x below the T where the yield-stress dissipation stops dominating J: the data barely
// see alpha_e. The fit must say so with an interval wider than the value, not a false precision.
TEST(Table2Fit, WeaklyConstrainedCoefficientGetsAWideInterval) {
  const fs::path dir = test_dir();
  Truth truth;
  truth.c.alpha_e = 2.2e-7;
  const FitReport rep = fit_synthetic(dir, cgcm::fit::testing::standard_runs(true), 1, {}, 0.03, truth);
  const auto& c = rep.at("alpha_e");
  ASSERT_TRUE(c.determined) << c.reason;
  EXPECT_LE(c.ci_low, 2.2e-7);
  EXPECT_GE(c.ci_high, 2.2e-7);
  EXPECT_GT(0.5 * (c.ci_high - c.ci_low), 2.2e-7);
  // alpha_coh3, seen directly in the same data, stays sharp
  EXPECT_LT(0.5 * (rep.at("alpha_coh3").ci_high - rep.at("alpha_coh3").ci_low), 0.1 * 0.8);
  EXPECT_FALSE(rep.at("alpha_coh3").unconstrained());
}

// "Unconstrained": the 95 % interval is at least as wide as the value (it reaches 0): such a
// coefficient is flagged "(yes)" in the table and constrained = 0 in the CSV.
TEST(Table2Fit, UnconstrainedMeansTheIntervalReachesZero) {
  cgcm::fit::CoefficientFit c;
  c.determined = true;
  c.value = 1.0;
  c.ci_low = -1.0, c.ci_high = 3.0;
  EXPECT_TRUE(c.unconstrained());
  c.ci_low = 0.5, c.ci_high = 1.5;
  EXPECT_FALSE(c.unconstrained());
  c.determined = false;
  c.ci_low = -1.0, c.ci_high = 3.0;
  EXPECT_FALSE(c.unconstrained());  // not determined is reported as such, not as unconstrained
}
