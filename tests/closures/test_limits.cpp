// Limits and consistency: Lun et al. recovered by eq. (3.10) with alpha_0 = 1, dilute
// limits, continuity of the min() bridges, cohesion -> 0, and the two cohesive PTE forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "closures/cohesive.hpp"
#include "closures/lun1984.hpp"
#include "closures/non_cohesive.hpp"

namespace cc = cgcm::closures;

namespace {

TEST(Limits, Eq310WithAlpha0EqualOneIsLun1984) {
  cc::Parameters p;
  p.alpha_0 = 1.0;
  for (double phi = 0.0; phi < 0.6; phi += 0.01) {
    EXPECT_NEAR(cc::shear_viscosity_collisional(phi, 0.01, p), cc::lun1984::shear_viscosity(phi, 0.01, p),
                1e-13 * cc::lun1984::shear_viscosity(phi, 0.01, p));
  }
}

TEST(Limits, PressureAndBulkViscosityAreLunAtDilation) {
  cc::Parameters p;
  for (double phi : {0.05, 0.2, 0.4, 0.58}) {
    EXPECT_NEAR(cc::pressure(phi, 0.02, p), cc::lun1984::pressure(phi, 0.02, p), 1e-13 * cc::pressure(phi, 0.02, p));
    EXPECT_NEAR(cc::bulk_viscosity(phi, 0.02, +1.0, p), cc::lun1984::bulk_viscosity(phi, 0.02, p),
                1e-13 * cc::lun1984::bulk_viscosity(phi, 0.02, p));
    EXPECT_NEAR(cc::bulk_viscosity(phi, 0.02, -1.0, p), 1.5 * cc::lun1984::bulk_viscosity(phi, 0.02, p),
                1e-13 * cc::lun1984::bulk_viscosity(phi, 0.02, p));
  }
}

TEST(Limits, DiluteLimits) {
  cc::Parameters p;
  const double T = 0.01, phi = 1e-9;
  // p -> rho_s phi T (ideal gas), g0 -> 1
  EXPECT_NEAR(cc::pressure(phi, T, p) / (p.rho_s * phi * T), 1.0, 1e-8);
  EXPECT_NEAR(cc::radial_distribution(0.0, p), 1.0, 0.0);
  // mu_s,c -> (2 + alpha_0)/6 * 5 sqrt(pi) / (48 eta (2 - eta)) rho d sqrt(T)
  const double eta = 0.95;
  const double dilute = 3.6 / 6.0 * 5.0 * std::sqrt(std::numbers::pi) / (48.0 * eta * (2.0 - eta)) * p.rho_s * p.d *
                        std::sqrt(T);
  EXPECT_NEAR(cc::shear_viscosity_collisional(phi, T, p) / dilute, 1.0, 1e-8);
  // bulk viscosity, dissipation, mu_s,g vanish like phi^2
  EXPECT_LT(cc::bulk_viscosity(phi, T, 0.0, p), 1e-15);
  EXPECT_LT(cc::dissipation(phi, T, 0.0, p), 1e-12);
  EXPECT_EQ(cc::shear_viscosity_gravitational(0.0, T, p), 0.0);
}

// The crossover temperature of a min() bridge is where the two branches are equal: for
// mu_s: a T = b sqrt(T) -> T* = (b/a)^2; for J: a T^2 = b T^{3/2} -> T* = (b/a)^2.
TEST(Limits, MinBridgesAreContinuousAtTheCrossover) {
  cc::Parameters p;
  for (double phi : {0.1, 0.3, 0.5}) {
    const double a = cc::shear_viscosity_gravitational(phi, 1.0, p);
    const double b = cc::shear_viscosity_collisional(phi, 1.0, p);
    const double Ts = (b / a) * (b / a);
    const double below = cc::shear_viscosity(phi, Ts * (1 - 1e-9), p);
    const double above = cc::shear_viscosity(phi, Ts * (1 + 1e-9), p);
    // a jump would show as O(1); the smooth T-dependence across +-1e-9 T* contributes <= 2e-9
    EXPECT_NEAR(below / above, 1.0, 2e-9) << phi;
    EXPECT_NEAR(cc::shear_viscosity_gravitational(phi, Ts, p) / cc::shear_viscosity_collisional(phi, Ts, p), 1.0, 1e-12);
    // gravitational branch below the crossover, collisional above
    EXPECT_EQ(cc::shear_viscosity(phi, 0.5 * Ts, p), cc::shear_viscosity_gravitational(phi, 0.5 * Ts, p));
    EXPECT_EQ(cc::shear_viscosity(phi, 2.0 * Ts, p), cc::shear_viscosity_collisional(phi, 2.0 * Ts, p));

    const double e = cc::effective_restitution(p);
    const double aj = cc::dissipation_gravitational(phi, 1.0, e, p);
    const double bj = cc::dissipation_J0(phi, 1.0, e, p);
    const double Tj = (bj / aj) * (bj / aj);
    // smooth part across +-1e-9 T*: J ~ T^2 below, T^{3/2} above -> at most 4e-9
    EXPECT_NEAR(cc::dissipation(phi, Tj * (1 - 1e-9), 0.0, p) / cc::dissipation(phi, Tj * (1 + 1e-9), 0.0, p), 1.0, 4e-9);
    EXPECT_NEAR(cc::dissipation_gravitational(phi, Tj, e, p) / cc::dissipation_J0(phi, Tj, e, p), 1.0, 1e-12);
    // errata #24: the two crossovers differ (fitted independently); keep it that way
    EXPECT_GT(std::abs(std::log(Tj / Ts)), 0.05) << phi;
  }
}

TEST(Limits, NoCohesionIsNonCohesive) {
  cc::Parameters p;  // hamaker = 0
  for (double phi : {0.05, 0.25, 0.5}) {
    for (double T : {1e-7, 1e-3, 1.0}) {
      EXPECT_EQ(cc::cohesive_pressure(phi, T, p), cc::pressure(phi, T, p));
      EXPECT_EQ(cc::cohesive_shear_stress(phi, T, 10.0, p), cc::shear_viscosity(phi, T, p) * 10.0);
      EXPECT_EQ(cc::cohesive_restitution(T, p), cc::effective_restitution(p));
      EXPECT_EQ(cc::cohesive_dissipation(phi, T, 0.3, 10.0, p), cc::dissipation(phi, T, 0.3, p));
    }
  }
}

TEST(Limits, CohesiveShearStressIsYieldStressAtRestAndKineticWhenAgitated) {
  cc::Parameters p;
  p.hamaker = 1e-18;
  const double phi = 0.4;
  const double ty = cc::yield_stress(phi, p);
  EXPECT_NEAR(cc::cohesive_shear_stress(phi, 0.0, 0.0, p), ty, 1e-15 * ty);
  // high T: W(x)/x -> ln(x)/x -> 0, the excess is negligible against the kinetic stress
  const double T = 10.0, gd = 1000.0;
  EXPECT_NEAR(cc::cohesive_shear_stress(phi, T, gd, p) / (cc::shear_viscosity(phi, T, p) * gd), 1.0, 1e-3);
}

TEST(Limits, CohesivePressureBranchesMeetAtPhiA) {
  cc::Parameters p;
  p.hamaker = 1e-18;
  const double lo = cc::cohesive_pressure(p.phi_a * (1 - 1e-12), 1e-6, p);
  const double hi = cc::cohesive_pressure(p.phi_a, 1e-6, p);
  EXPECT_NEAR(lo, hi, 1e-9 * std::abs(hi));
}

// Errata #5: the Table 2 and eq. (3.34) forms agree only when gammadot = alpha_coh3 sqrt(T)/d.
TEST(Limits, CohesivePteFormsAgreeWhereThePaperSaysTheyDo) {
  cc::Parameters p;
  p.hamaker = 1e-18;
  const double phi = 0.35, T = 1e-4;
  const double gd = p.alpha_coh3 * std::sqrt(T) / p.d;
  cc::Parameters q = p;
  q.cohesive_pte_form = cc::CohesivePteForm::eq334;
  const double table2 = cc::cohesive_dissipation(phi, T, 0.0, gd, p);
  const double eq334 = cc::cohesive_dissipation(phi, T, 0.0, gd, q);
  EXPECT_NEAR(table2 / eq334, 1.0, 1e-13);
  EXPECT_GT(std::abs(cc::cohesive_dissipation(phi, T, 0.0, 2 * gd, q) / cc::cohesive_dissipation(phi, T, 0.0, 2 * gd, p) - 1),
            1e-3);
}

// The net source equals production - dissipation where that difference is well conditioned,
// and stays exact in the eq334 form at low T, where the difference cancels catastrophically.
TEST(Limits, CohesivePteNetSourceIsCancellationFree) {
  for (auto form : {cc::CohesivePteForm::table2, cc::CohesivePteForm::eq334}) {
    cc::Parameters p;
    p.hamaker = 1e-18;
    p.cohesive_pte_form = form;
    const double phi = 0.3, T = 1e-2, div = -3.0, gd = 50.0;
    const double net = cc::cohesive_pte_net_source(phi, T, div, gd, p);
    const double diff = cc::cohesive_production(phi, T, div, gd, p) - cc::cohesive_dissipation(phi, T, div, gd, p);
    EXPECT_NEAR(net, diff, 1e-12 * std::abs(cc::cohesive_production(phi, T, div, gd, p)));
  }
  cc::Parameters p;
  p.hamaker = 1e-18;
  p.cohesive_pte_form = cc::CohesivePteForm::eq334;
  const double phi = 0.4, T = 1e-12, gd = 10.0;
  // hand form: mu_s^* gd^2 - J(e_coh); at T = 1e-12 e_coh = 0
  const double hand = cc::shear_viscosity(phi, T, p) * gd * gd - cc::dissipation(phi, T, 0.0, 0.0, p);
  EXPECT_NEAR(cc::cohesive_pte_net_source(phi, T, 0.0, gd, p), hand, 1e-14 * std::abs(hand));
  EXPECT_NE(hand, 0.0);
}

// e_coh from eq. (3.33): the restitution of a head-on cohesive collision at v^2 = T.
TEST(Limits, CohesiveRestitutionThreshold) {
  cc::Parameters p;
  p.hamaker = 1e-18;
  const double e = cc::effective_restitution(p);
  const double m = p.rho_s * std::numbers::pi * std::pow(p.d, 3) / 6.0;
  const double F = p.hamaker * p.d / (24.0 * p.s_min * p.s_min);
  const double Tcrit = p.alpha_e * F * p.d / (m * e * e);
  EXPECT_EQ(cc::cohesive_restitution(0.999 * Tcrit, p), 0.0);
  EXPECT_GT(cc::cohesive_restitution(1.001 * Tcrit, p), 0.0);
  EXPECT_NEAR(cc::cohesive_restitution(4.0 * Tcrit, p), e * std::sqrt(0.75), 1e-14);
}

}  // namespace
