// Drag laws (solver/physics/drag.hpp). Reference values are hand formulas written out
// here independently of the library (Stokes drag, Gidaspow's beta, the Beetstra
// F(phi, Re) exactly as printed in Beetstra et al. 2007).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "solver/physics/drag.hpp"

namespace cp = cgcm::physics;

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kD = 75e-6;
constexpr double kRhoG = 1.3;
constexpr double kMu = 1.8e-5;

// slip speed giving Reynolds number re = eps rho d slip / mu
double slip_for(double re, double eps) { return re * kMu / (eps * kRhoG * kD); }
cp::DragState state(double eps, double slip) { return cp::DragState{kD, eps, slip, kRhoG, kMu}; }
double stokes() { return 3.0 * kPi * kMu * kD; }
}  // namespace

TEST(WenYu, StokesLimitIsThreePiMuD) {
  // Re = 1e-9, eps = 1: f = 3 pi mu d w (1 + 0.15 Re^0.687), correction ~1e-7.
  const double w = slip_for(1e-9, 1.0);
  const cp::DragLaw law;
  EXPECT_NEAR(law.coefficient(state(1.0, w)) / stokes(), 1.0, 2e-7);
  EXPECT_NEAR(law.force(state(1.0, w)) / (stokes() * w), 1.0, 2e-7);
}

TEST(WenYu, ReOneIsSchillerNaumann115AndVoidageExponent) {
  // Re = 1: C_d Re/24 = 1.15 exactly; eps = 0.5 multiplies Stokes drag by 0.5^-2.65.
  EXPECT_NEAR(cp::wen_yu_coefficient(state(1.0, slip_for(1.0, 1.0))) / stokes(), 1.15, 1e-14);
  EXPECT_NEAR(cp::wen_yu_coefficient(state(0.5, slip_for(1.0, 0.5))) / stokes(), 1.15 * std::pow(2.0, 2.65),
              1e-13);
}

TEST(WenYu, MatchesGidaspowFormAtRe50) {
  // f_d = (pi/8) C_d rho d^2 eps^-1.65 w^2, beta = (3/4) C_d eps phi rho w eps^-2.65 / d
  const double eps = 0.7;
  const double re = 50.0;
  const double w = slip_for(re, eps);
  const double cd = 24.0 / re * (1.0 + 0.15 * std::pow(re, 0.687));
  const double f_ref = kPi / 8.0 * cd * kRhoG * kD * kD * std::pow(eps, -1.65) * w * w;
  const double beta_ref = 0.75 * cd * eps * (1.0 - eps) * kRhoG * w * std::pow(eps, -2.65) / kD;
  const cp::DragLaw law;
  EXPECT_NEAR(law.force(state(eps, w)) / f_ref, 1.0, 1e-13);
  EXPECT_NEAR(law.beta(state(eps, w)) / beta_ref, 1.0, 1e-13);
  EXPECT_NEAR(cp::wen_yu_cd(re) / cd, 1.0, 1e-14);
  EXPECT_NEAR(cp::drag_reynolds(state(eps, w)), re, 1e-12);
}

TEST(WenYu, NewtonRegimeIsQuadratic) {
  // Re = 5000, eps = 1: f = 0.44 (pi/8) rho d^2 w^2.
  const double w = slip_for(5000.0, 1.0);
  EXPECT_NEAR(cp::DragLaw{}.force(state(1.0, w)) / (0.44 * kPi / 8.0 * kRhoG * kD * kD * w * w), 1.0, 1e-13);
}

TEST(WenYu, JumpAtRe1000IsThePublishedOneOf0p4Percent) {
  // As published the law is not continuous at Re = 1000: C_d goes from
  // 24/1000 (1 + 0.15 1000^0.687) = 0.43829 to 0.44. Checked on both sides.
  const double below = cp::wen_yu_coefficient(state(1.0, slip_for(1000.0 * (1.0 - 1e-9), 1.0)));
  const double above = cp::wen_yu_coefficient(state(1.0, slip_for(1000.0 * (1.0 + 1e-9), 1.0)));
  const double cd_sn = 0.024 * (1.0 + 0.15 * std::pow(1000.0, 0.687));
  EXPECT_NEAR(cd_sn, 0.43829, 1e-5);
  EXPECT_NEAR(above / below, 0.44 / cd_sn, 1e-8);
  EXPECT_LT(above / below - 1.0, 0.005);
}

TEST(WenYu, ZeroSlipGivesZeroForceAndFiniteCoefficient) {
  const cp::DragLaw law;
  const auto s = state(0.6, 0.0);
  EXPECT_EQ(law.force(s), 0.0);
  EXPECT_NEAR(law.coefficient(s) / (stokes() * std::pow(0.6, -2.65)), 1.0, 1e-14);
  EXPECT_TRUE(std::isfinite(law.beta(s)));
}

TEST(Beetstra, DiluteStokesLimitIsThreePiMuD) {
  const cp::DragLaw law{cp::DragModel::beetstra, {}, {}};
  EXPECT_NEAR(law.coefficient(state(1.0, 0.0)) / stokes(), 1.0, 1e-15);
  EXPECT_NEAR(law.coefficient(state(1.0, slip_for(1e-9, 1.0))) / stokes(), 1.0, 1e-9);
}

TEST(Beetstra, AgreesWithWenYuInDiluteStokesLimit) {
  // Beetstra's eps F = 1 + 1.5 sqrt(phi) + O(phi); Wen & Yu eps^-2.65 = 1 + O(phi).
  const cp::DragLaw wy;
  const cp::DragLaw bvk{cp::DragModel::beetstra, {}, {}};
  for (double phi : {1e-6, 1e-8, 1e-10}) {
    const double eps = 1.0 - phi;
    const auto s = state(eps, slip_for(1e-8, eps));
    EXPECT_NEAR(bvk.coefficient(s) / wy.coefficient(s), 1.0, 2.0 * std::sqrt(phi)) << "phi = " << phi;
  }
}

TEST(Beetstra, MatchesPublishedFormulaInDenseInertialState) {
  const double phi = 0.4;
  const double eps = 1.0 - phi;
  const double re = 20.0;
  const double f_ref = 10.0 * phi / (eps * eps) + eps * eps * (1.0 + 1.5 * std::sqrt(phi)) +
                       0.413 * re / (24.0 * eps * eps) * (1.0 / eps + 3.0 * phi * eps + 8.4 * std::pow(re, -0.343)) /
                           (1.0 + std::pow(10.0, 3.0 * phi) * std::pow(re, -(1.0 + 4.0 * phi) / 2.0));
  EXPECT_NEAR(cp::beetstra_normalized_drag(phi, re) / f_ref, 1.0, 1e-13);
  const double w = slip_for(re, eps);
  const cp::DragLaw law{cp::DragModel::beetstra, {}, {}};
  // f_d = 3 pi mu d eps F w ; beta = 18 mu eps phi F / d^2
  EXPECT_NEAR(law.force(state(eps, w)) / (3.0 * kPi * kMu * kD * eps * f_ref * w), 1.0, 1e-13);
  EXPECT_NEAR(law.beta(state(eps, w)) / (18.0 * kMu * eps * phi * f_ref / (kD * kD)), 1.0, 1e-13);
}

TEST(Beetstra, StokesDenseLimitIsCarmanLike) {
  // Re = 0: F = 10 phi/eps^2 + eps^2 (1 + 1.5 sqrt(phi)); phi = 0.3.
  const double ref = 10.0 * 0.3 / 0.49 + 0.49 * (1.0 + 1.5 * std::sqrt(0.3));
  EXPECT_NEAR(cp::beetstra_normalized_drag(0.3, 0.0), ref, 1e-14);
  EXPECT_NEAR(cp::beetstra_normalized_drag(0.3, 1e-12) / ref, 1.0, 1e-12);
  const cp::DragLaw law{cp::DragModel::beetstra, {}, {}};
  EXPECT_EQ(law.force(state(0.7, 0.0)), 0.0);
}

TEST(DragLaws, VoidFractionIsClampedToFloorAndOne) {
  for (const auto model : {cp::DragModel::wen_yu, cp::DragModel::beetstra}) {
    const cp::DragLaw law{model, {}, {}};
    const double w = 0.05;
    const double at_floor = law.coefficient(state(cp::kDragVoidFloor, w));
    EXPECT_TRUE(std::isfinite(at_floor));
    for (double eps : {0.0, -0.5, 1e-6, 0.19}) {
      EXPECT_EQ(law.coefficient(state(eps, w)), at_floor) << cp::to_string(model) << " eps=" << eps;
      EXPECT_EQ(law.beta(state(eps, w)), law.beta(state(cp::kDragVoidFloor, w)));
    }
    EXPECT_EQ(law.coefficient(state(1.2, w)), law.coefficient(state(1.0, w)));
    EXPECT_EQ(law.beta(state(1.2, w)), 0.0);  // phi = 0 after clamping: no particles, no exchange
    EXPECT_TRUE(std::isnan(law.coefficient(state(std::numeric_limits<double>::quiet_NaN(), w))));
  }
  // beta at the floor uses phi = 1 - floor = 0.8: beta = 0.8 gamma_p / V_p
  const cp::DragLaw wy;
  const auto s = state(0.0, 0.05);
  EXPECT_NEAR(wy.beta(s) / (0.8 * wy.coefficient(s) / (kPi * kD * kD * kD / 6.0)), 1.0, 1e-14);
}

TEST(DragLaws, ParseAndName) {
  EXPECT_EQ(cp::parse_drag_model("wen_yu"), cp::DragModel::wen_yu);
  EXPECT_EQ(cp::parse_drag_model("beetstra"), cp::DragModel::beetstra);
  EXPECT_FALSE(cp::parse_drag_model("ergun").has_value());
  EXPECT_EQ(cp::to_string(cp::DragModel::beetstra), "beetstra");
  EXPECT_EQ(cp::parse_drag_model(cp::to_string(cp::DragModel::wen_yu)), cp::DragModel::wen_yu);
}
