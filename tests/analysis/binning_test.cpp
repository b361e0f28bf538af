// Binning, standard errors and least squares against hand calculations.
#include "figures/analysis/binning.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "figures/analysis/extraction.hpp"
#include "figures/analysis/least_squares.hpp"

using namespace cgcm::analysis;

namespace {
Sample make(std::size_t snap, double phi, double T, double p, double div = 0.0) {
  Sample s;
  s.snapshot = snap;
  s.q[static_cast<std::size_t>(Q::phi)] = phi;
  s.q[static_cast<std::size_t>(Q::T)] = T;
  s.q[static_cast<std::size_t>(Q::p)] = p;
  s.q[static_cast<std::size_t>(Q::div_u)] = div;
  s.q[static_cast<std::size_t>(Q::rho_s)] = 1500.0;
  return s;
}
}  // namespace

TEST(Binning, AxisEdges) {
  const Axis lin{Q::phi, 0.0, 0.6, 20, false};
  EXPECT_EQ(lin.bin_of(0.0), 0);
  EXPECT_EQ(lin.bin_of(0.105), 3);  // [0.09, 0.12)
  EXPECT_EQ(lin.bin_of(0.6), -1);
  EXPECT_EQ(lin.bin_of(-1e-9), -1);
  EXPECT_EQ(lin.bin_of(std::nan("")), -1);
  EXPECT_NEAR(lin.lower(3), 0.09, 1e-15);
  const Axis lg{Q::T, 1e-6, 1e-2, 4, true};  // one bin per decade
  EXPECT_EQ(lg.bin_of(5e-6), 0);
  EXPECT_EQ(lg.bin_of(2e-4), 2);
  EXPECT_EQ(lg.bin_of(0.0), -1);
  EXPECT_NEAR(lg.lower(2), 1e-4, 1e-18);
}

TEST(Binning, CountsMeansAndSnapshotStandardErrors) {
  // Bin A = (phi bin 0, T bin 0): snapshot 0: p = 1, 3 (mean 2); snapshot 1: p = 4 (mean 4);
  //   snapshot 2: p = 5, 7, 9 (mean 7). Snapshot means 2, 4, 7: mean 13/3,
  //   s^2 = ((2-13/3)^2 + (4-13/3)^2 + (7-13/3)^2)/2 = (49/9 + 1/9 + 64/9)/2 = 57/9,
  //   se = sqrt(57/9)/sqrt(3) = sqrt(57)/(3 sqrt 3); pooled = (1+3+4+5+7+9)/6 = 29/6; count 6.
  // Bin B = (phi bin 1, T bin 1): 2 samples of snapshot 0 -> dropped with min_count 3.
  // One sample outside (T = 0 on a log axis).
  std::vector<Sample> v{make(0, 0.1, 2.0, 1), make(0, 0.2, 3.0, 3), make(1, 0.15, 2.5, 4), make(2, 0.1, 2.0, 5),
                        make(2, 0.1, 2.0, 7), make(2, 0.1, 2.0, 9), make(0, 0.7, 50.0, 1), make(0, 0.8, 60.0, 1),
                        make(1, 0.1, 0.0, 1)};
  const std::vector<Axis> axes{{Q::phi, 0.0, 1.0, 2, false}, {Q::T, 1.0, 100.0, 2, true}};
  const BinTable t = bin_samples(v, axes, 3);
  ASSERT_EQ(t.bins.size(), 1u);
  ASSERT_EQ(t.dropped.size(), 1u);
  EXPECT_EQ(t.samples_outside, 1u);
  const Bin& a = t.bins[0];
  EXPECT_EQ(a.index, (std::vector<std::size_t>{0, 0}));
  EXPECT_EQ(a.count, 6u);
  EXPECT_EQ(a.n_snapshots, 3u);
  EXPECT_NEAR(a[Q::p].mean, 13.0 / 3.0, 1e-14);
  EXPECT_NEAR(a[Q::p].se, std::sqrt(57.0) / (3.0 * std::sqrt(3.0)), 1e-14);
  EXPECT_NEAR(a[Q::p].pooled, 29.0 / 6.0, 1e-14);
  EXPECT_EQ(t.dropped[0].index, (std::vector<std::size_t>{1, 1}));
  EXPECT_EQ(t.dropped[0].count, 2u);
  EXPECT_TRUE(std::isnan(t.dropped[0][Q::p].se));  // one snapshot: no snapshot-to-snapshot error
}

TEST(LeastSquares, WeightedByHand) {
  // x = 0..3, y = 1, 3, 4, 7, sigma = 1, 1, 2, 2 -> w = 1, 1, 1/4, 1/4:
  // S = 5/2, Sx = 9/4, Sy = 27/4, Sxx = 17/4, Sxy = 41/4, D = 89/16;
  // b = 167/89, a = 90/89, var b = 40/89, var a = 68/89, cov = -36/89, chi2 = 17/89.
  const std::vector<double> x{0, 1, 2, 3}, y{1, 3, 4, 7}, s{1, 1, 2, 2};
  const LinearFit f = fit_line(x, y, s);
  ASSERT_TRUE(f.ok);
  EXPECT_TRUE(f.weighted);
  EXPECT_NEAR(f.slope, 167.0 / 89.0, 1e-13);
  EXPECT_NEAR(f.intercept, 90.0 / 89.0, 1e-13);
  EXPECT_NEAR(f.se_slope, std::sqrt(40.0 / 89.0), 1e-13);
  EXPECT_NEAR(f.se_intercept, std::sqrt(68.0 / 89.0), 1e-13);
  EXPECT_NEAR(f.cov, -36.0 / 89.0, 1e-13);
  EXPECT_NEAR(f.chi2, 17.0 / 89.0, 1e-13);
  EXPECT_EQ(f.dof, 2u);
}

TEST(LeastSquares, OrdinaryWhenAnErrorIsMissing) {
  // Same points, one sigma NaN -> unweighted: b = 1.9, a = 0.9, RSS = 0.7, s^2 = 0.35,
  // var b = s^2 * 4/20 = 0.07, var a = s^2 * 14/20 = 0.245.
  const std::vector<double> x{0, 1, 2, 3}, y{1, 3, 4, 7}, s{1, std::nan(""), 2, 2};
  const LinearFit f = fit_line(x, y, s);
  ASSERT_TRUE(f.ok);
  EXPECT_FALSE(f.weighted);
  EXPECT_NEAR(f.slope, 1.9, 1e-13);
  EXPECT_NEAR(f.intercept, 0.9, 1e-13);
  EXPECT_NEAR(f.chi2, 0.7, 1e-13);
  EXPECT_NEAR(f.se_slope, std::sqrt(0.07), 1e-13);
  EXPECT_NEAR(f.se_intercept, std::sqrt(0.245), 1e-13);
  // degenerate: all x equal, or one point
  EXPECT_FALSE(fit_line(std::vector<double>{1, 1}, std::vector<double>{1, 2}).ok);
  EXPECT_FALSE(fit_line(std::vector<double>{1}, std::vector<double>{1}).ok);
}

TEST(Extraction, PressureBulkViscosityAndPteFromTripleBins) {
  // One (phi, T) bin; div axis [-3, 3) with 7 bins of width 6/7: bins 0-2 compaction,
  // bin 3 = [-3/7, 3/7) holds 0, bins 4-6 dilation. Samples are exact
  // lines: p = 10 - mu div with mu = 4 (compaction, div < 0) and 2 (dilation);
  // production = J0 + Ju div with J0 = 5, Ju = -3. Two snapshots with the same values per
  // bin except a +-0.1 offset on p in the central bin (se = 0.1 there).
  std::vector<Sample> v;
  const double w = 6.0 / 7.0;
  for (std::size_t snap = 0; snap < 2; ++snap) {
    for (int b = 0; b < 7; ++b) {
      const double div = -3.0 + (b + 0.5) * w;
      for (int k = 0; k < 4; ++k) {
        Sample s = make(snap, 0.3, 1e-3, 0.0, div);
        const double mu = div < 0 ? 4.0 : 2.0;
        double p = 10.0 - mu * div;
        if (b == 3) p = 10.0 + (snap == 0 ? 0.1 : -0.1);
        s.q[static_cast<std::size_t>(Q::p)] = p;
        s.q[static_cast<std::size_t>(Q::production)] = 5.0 - 3.0 * div;
        s.q[static_cast<std::size_t>(Q::rho_phi_T)] = 4.0;
        v.push_back(s);
      }
    }
  }
  const std::vector<Axis> axes{{Q::phi, 0.0, 0.6, 1, false}, {Q::T, 1e-4, 1e-2, 1, true}, {Q::div_u, -3, 3, 7, false}};
  const BinTable t = bin_samples(v, axes, 8);
  ASSERT_EQ(t.bins.size(), 7u);
  const auto groups = extract_div_groups(t);
  ASSERT_EQ(groups.size(), 1u);
  const DivGroup& g = groups[0];
  ASSERT_TRUE(g.has_p);
  EXPECT_NEAR(g.p.value, 10.0, 1e-12);
  // snapshot means 10.1, 9.9: s = sqrt(0.02), se = s / sqrt(2) = 0.1
  EXPECT_NEAR(g.p.se, 0.1, 1e-12);
  EXPECT_NEAR(g.p_over_rho_phi_T.value, 2.5, 1e-12);
  EXPECT_NEAR(g.p_over_rho_T.value, 10.0 / (1500.0 * 1e-3), 1e-9);
  EXPECT_EQ(g.compaction_bins, 3u);
  EXPECT_EQ(g.dilation_bins, 3u);
  // mu_b = slope of p against -div
  EXPECT_NEAR(g.mu_b_compaction.slope, 4.0, 1e-12);
  EXPECT_NEAR(g.mu_b_compaction.intercept, 10.0, 1e-12);
  EXPECT_NEAR(g.mu_b_dilation.slope, 2.0, 1e-12);
  EXPECT_NEAR(g.J.intercept, 5.0, 1e-12);
  EXPECT_NEAR(g.J.slope, -3.0, 1e-12);
  EXPECT_THROW((void)extract_div_groups(bin_samples(v, std::vector<Axis>(axes.begin(), axes.begin() + 2), 1)),
               std::invalid_argument);
}

TEST(Extraction, ShearViscosityIsTheRatioOfSnapshotMeans) {
  // One bin, two snapshots. Snapshot 0: (num, den) = (2, 1), (4, 3) -> means 3, 2 -> ratio 1.5.
  // Snapshot 1: (6, 2), (2, 2) -> means 4, 2 -> ratio 2. mu_s = 1.75 +- 0.25
  // (s = 0.3536, /sqrt 2). Per-cell ratios: 2, 4/3, 3, 1 -> snapshot means 5/3, 2 -> 11/6.
  std::vector<Sample> v;
  const double nd[4][2] = {{2, 1}, {4, 3}, {6, 2}, {2, 2}};
  for (int k = 0; k < 4; ++k) {
    Sample s = make(k < 2 ? 0 : 1, 0.3, 1e-3, 1.0);
    s.q[static_cast<std::size_t>(Q::mu_s_num)] = nd[k][0];
    s.q[static_cast<std::size_t>(Q::mu_s_den)] = nd[k][1];
    s.q[static_cast<std::size_t>(Q::mu_s)] = nd[k][0] / nd[k][1];
    v.push_back(s);
  }
  const std::vector<Axis> axes{{Q::phi, 0.0, 0.6, 1, false}, {Q::T, 1e-4, 1e-2, 1, true}};
  const auto pts = extract_shear(bin_samples(v, axes, 1));
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_NEAR(pts[0].mu_s.value, 1.75, 1e-14);
  EXPECT_NEAR(pts[0].mu_s.se, 0.25, 1e-14);
  EXPECT_NEAR(pts[0].mu_s_cell.value, 11.0 / 6.0, 1e-14);
}

TEST(Extraction, PerCellShearStressKeepsAYieldStressTheRatioEstimateShrinks) {
  // Cells of a yield-stress material, tau = 2 tau_y S / gamma_dot (|tau| = tau_y at any
  // gamma_dot), with gamma_dot = 1, 2, 3, 6 in one bin of one snapshot: tau:2S = 2 tau_y
  // gamma_dot and 2S:2S = 2 gamma_dot^2. The bin mean of the per-cell stress tau_s = tau:2S /
  // (2 gamma_dot) is tau_y; the ratio estimate times the mean gamma_dot is
  // tau_y <gamma_dot>^2 / <gamma_dot^2> = tau_y 9 / 12.5 = 0.72 tau_y (eq. 3.29's yield term
  // read through the Newtonian estimator). A Newtonian cell population (tau = mu 2S) gives
  // mu <gamma_dot> both ways.
  const double tau_y = 0.04, mu = 2e-3;
  std::vector<Sample> yield, newtonian;
  for (double g : {1.0, 2.0, 3.0, 6.0}) {
    Sample s = make(0, 0.3, 1e-3, 1.0);
    s.q[static_cast<std::size_t>(Q::gamma_dot)] = g;
    s.q[static_cast<std::size_t>(Q::mu_s_den)] = 2.0 * g * g;
    Sample y = s, n = s;
    y.q[static_cast<std::size_t>(Q::mu_s_num)] = 2.0 * tau_y * g;
    y.q[static_cast<std::size_t>(Q::tau_s)] = y[Q::mu_s_num] / (2.0 * g);  // as cell_fields computes it
    n.q[static_cast<std::size_t>(Q::mu_s_num)] = mu * 2.0 * g * g;
    n.q[static_cast<std::size_t>(Q::tau_s)] = n[Q::mu_s_num] / (2.0 * g);
    yield.push_back(y);
    newtonian.push_back(n);
  }
  const std::vector<Axis> axes{{Q::phi, 0.0, 0.6, 1, false}, {Q::T, 1e-4, 1e-2, 1, true}};
  const auto py = extract_shear(bin_samples(yield, axes, 1));
  const auto pn = extract_shear(bin_samples(newtonian, axes, 1));
  ASSERT_EQ(py.size(), 1u);
  ASSERT_EQ(pn.size(), 1u);
  EXPECT_NEAR(py[0].tau_s.value, tau_y, 1e-15);
  EXPECT_NEAR(py[0].mu_s.value * py[0].gamma_dot, 0.72 * tau_y, 1e-15);
  EXPECT_NEAR(pn[0].tau_s.value, mu * 3.0, 1e-15);
  EXPECT_NEAR(pn[0].mu_s.value * pn[0].gamma_dot, mu * 3.0, 1e-15);
}
