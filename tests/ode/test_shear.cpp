// System 2: homogeneous simple shear. Steady T from CVODE = KINSOL root = hand closed form
// on each power-law branch of the min() bridges; cohesive forms; gammadot -> 0 yield stress.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "closures/parameters.hpp"
#include "hand_reference.hpp"
#include "reproduce/ode/homogeneous_shear.hpp"

namespace cgcm::ode {
namespace {

using test::Hand;

// mu_s = min(cmu T, Kmu sqrt T), J = min(cJ T^2, KJ T^1.5): four candidate balances
//   (g,g): T = cmu gd^2 / cJ        (c,c): T = Kmu gd^2 / KJ
//   (g,c): T = (cmu gd^2 / KJ)^2    (c,g): T = (Kmu gd^2 / cJ)^(2/3)
// exactly one is consistent with its own branch conditions (P/D strictly decreases in T).
double hand_steady_T(const Hand& h, double phi, double gd, int* n_consistent) {
  const double cmu = h.cmu(phi), Kmu = h.Kmu(phi), cJ = h.cJ(phi), KJ = h.KJ(phi);
  const double cand[4] = {cmu * gd * gd / cJ, Kmu * gd * gd / KJ, std::pow(cmu * gd * gd / KJ, 2.0),
                          std::pow(Kmu * gd * gd / cJ, 2.0 / 3.0)};
  const bool mu_g[4] = {true, false, true, false}, J_g[4] = {true, false, false, true};
  double T = -1.0;
  *n_consistent = 0;
  for (int i = 0; i < 4; ++i) {
    const double s = std::sqrt(cand[i]);
    const bool mug = cmu * cand[i] <= Kmu * s, jg = cJ * cand[i] * cand[i] <= KJ * cand[i] * s;
    if (mug == mu_g[i] && jg == J_g[i]) {
      T = cand[i];
      ++*n_consistent;
    }
  }
  return T;
}

TEST(HomogeneousShear, NonCohesiveSteadyStateMatchesHandBranchesOverSixDecades) {
  const Hand h;
  closures::Parameters p;
  const double phi = 0.3;
  int branches_seen[4] = {0, 0, 0, 0};
  for (double gd = 1e-1; gd <= 1.001e5; gd *= std::sqrt(10.0)) {
    int n = 0;
    const double T_hand = hand_steady_T(h, phi, gd, &n);
    ASSERT_EQ(n, 1) << "gd=" << gd;
    const SteadyState cv = steady_by_cvode(p, phi, gd, ShearModel::non_cohesive, 10.0 * T_hand);
    ASSERT_GE(cv.flag, 0) << Cvode::flag_name(cv.flag);
    ASSERT_TRUE(cv.converged);
    const BalanceRoot kr = steady_by_kinsol(p, phi, gd, ShearModel::non_cohesive, 0.1 * T_hand);
    ASSERT_GE(kr.kinsol_flag, 0);
    EXPECT_TRUE(kr.stable);
    EXPECT_NEAR(cv.T / T_hand, 1.0, 1e-9) << "gd=" << gd;
    EXPECT_NEAR(kr.T / T_hand, 1.0, 1e-12) << "gd=" << gd;
    const auto roots = balance_roots(p, phi, gd, ShearModel::non_cohesive, 1e-20, 1e6);
    ASSERT_EQ(roots.size(), 1u);
    EXPECT_NEAR(roots[0].T / T_hand, 1.0, 1e-12);
    const double s = std::sqrt(T_hand);
    ++branches_seen[(h.cmu(phi) * T_hand <= h.Kmu(phi) * s ? 0 : 1) + (h.cJ(phi) * s <= h.KJ(phi) ? 0 : 2)];
    std::printf("  gd=%9.3e T=%.6e  CVODE: t=%.2e kinks=%ld %s | KINSOL iters=%ld\n", gd, cv.T, cv.t, cv.n_kinks,
                cv.stats.summary().c_str(), kr.stats.newton_iters);
  }
  // The sweep crosses the gravitational (g,g), the mixed and the collisional (c,c) branches.
  EXPECT_GT(branches_seen[0], 0);  // (mu_g, J_g)
  EXPECT_GT(branches_seen[2], 0);  // (mu_g, J_c): T_mu > T_J at phi = 0.3 (errata #24)
  EXPECT_GT(branches_seen[3], 0);  // (mu_c, J_c)
}

TEST(HomogeneousShear, ConstrainedTFormGivesTheSameSteadyState) {
  closures::Parameters p;
  SteadyOptions o;
  o.form = TForm::constrained;
  o.atol = 1e-30;
  for (double gd : {1.0, 1e2, 1e4}) {
    const SteadyState a = steady_by_cvode(p, 0.3, gd, ShearModel::non_cohesive, 1e-2);
    const SteadyState b = steady_by_cvode(p, 0.3, gd, ShearModel::non_cohesive, 1e-2, o);
    ASSERT_TRUE(a.converged && b.converged);
    EXPECT_NEAR(b.T / a.T, 1.0, 1e-8);
  }
}

TEST(HomogeneousShear, CohesiveWithZeroHamakerIsNonCohesive) {
  closures::Parameters p;  // hamaker = 0
  for (double gd : {1.0, 1e3}) {
    const BalanceRoot a = steady_by_kinsol(p, 0.3, gd, ShearModel::non_cohesive, 1e-3);
    const BalanceRoot b = steady_by_kinsol(p, 0.3, gd, ShearModel::cohesive, 1e-3);
    ASSERT_GE(a.kinsol_flag, 0);
    ASSERT_GE(b.kinsol_flag, 0);
    EXPECT_NEAR(b.T / a.T, 1.0, 1e-12);
  }
}

// Both published cohesive forms: every stable root found by the scan is reached by CVODE
// from a start next to it, and CVODE from far away ends on one of the stable roots.
TEST(HomogeneousShear, CohesiveSteadyStatesCvodeEqualsKinsolBothForms) {
  for (auto form : {closures::CohesivePteForm::table2, closures::CohesivePteForm::eq334}) {
    closures::Parameters p;
    p.hamaker = 1e-18;  // Bo* = 960
    p.cohesive_pte_form = form;
    for (double gd : {1e-3, 1e-1, 1.0, 10.0, 1e2, 1e3, 1e4}) {
      const auto roots = balance_roots(p, 0.3, gd, ShearModel::cohesive, 1e-24, 1e4);
      ASSERT_GE(roots.size(), 1u) << "gd=" << gd;
      ASSERT_EQ(roots.size() % 2, 1u);  // P/D > 1 at T -> 0, < 1 at T -> inf
      for (const auto& r : roots) {
        ASSERT_NE(r.kinsol_flag, -100) << "KINSOL left its bracket, gd=" << gd;
        if (!r.stable) continue;
        const SteadyState cv = steady_by_cvode(p, 0.3, gd, ShearModel::cohesive, r.T * 1.05);
        ASSERT_GE(cv.flag, 0);
        ASSERT_TRUE(cv.converged);
        EXPECT_NEAR(cv.T / r.T, 1.0, 1e-8) << "gd=" << gd;
      }
      const SteadyState far = steady_by_cvode(p, 0.3, gd, ShearModel::cohesive, 1.0);
      ASSERT_GE(far.flag, 0);
      ASSERT_TRUE(far.converged);
      bool on_a_root = false;
      for (const auto& r : roots) on_a_root |= r.stable && std::abs(far.T / r.T - 1.0) < 1e-8;
      EXPECT_TRUE(on_a_root) << "gd=" << gd;
      std::printf("  %s gd=%8.1e: %zu root(s), CVODE from T=1: T=%.6e (%s)\n",
                  form == closures::CohesivePteForm::table2 ? "table2" : "eq334 ", gd, roots.size(), far.T,
                  far.stats.summary().c_str());
    }
  }
}

TEST(HomogeneousShear, YieldStressPlateauAsShearRateVanishes) {
  const Hand h;
  for (auto form : {closures::CohesivePteForm::table2, closures::CohesivePteForm::eq334}) {
    closures::Parameters p;
    p.hamaker = 1e-18;
    p.cohesive_pte_form = form;
    const double phi = 0.3, tau_y = h.tau_y(phi, 1e-18);
    const double e = h.e_eff();
    const double T_clamp = 1e-7 * h.F_max(1e-18) * h.d / (h.mass() * e * e);
    for (double gd : {1e-2, 1e-3, 1e-4}) {
      // Hand steady T at vanishing shear (T far below the e_coh clamp and the min() switches):
      //   table2: the yield terms dominate, tau_y W/x (gd - 1.2 sqrt(T)/d) = 0 -> T = (gd d/1.2)^2
      //   eq334:  mu_s,g gd^2 = J_coll,g(e_coh = 0) -> T = alpha_mus d^2 gd^2 / alpha_Jg
      const double T_hand = form == closures::CohesivePteForm::table2 ? std::pow(gd * h.d / 1.2, 2)
                                                                      : 8.0 * h.d * h.d * gd * gd / 45.0;
      ASSERT_LT(T_hand, 1e-3 * T_clamp);
      const SteadyState cv = steady_by_cvode(p, phi, gd, ShearModel::cohesive, 1e-3);
      ASSERT_GE(cv.flag, 0);
      ASSERT_TRUE(cv.converged);
      ASSERT_GT(cv.T, 0.0);
      const double stress = shear_stress(p, phi, cv.T, gd, ShearModel::cohesive);
      std::printf("  gd=%.0e T=%.3e stress/tau_y=%.9f %s\n", gd, cv.T, stress / tau_y, cv.stats.summary().c_str());
      EXPECT_NEAR(stress / tau_y, 1.0, 1e-6);
      EXPECT_NEAR(cv.T / T_hand, 1.0, 1e-3);  // table2: O(mu_s gd / tau_y, J / (tau_y gd)) corrections
    }
  }
}

}  // namespace
}  // namespace cgcm::ode
