// Terminal velocity (solver/physics/terminal_velocity.hpp) against closed forms for
// drag evaluators whose balance is solvable by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "solver/physics/terminal_velocity.hpp"

namespace cp = cgcm::physics;

namespace {
constexpr double kPi = std::numbers::pi;
const cp::SettlingParticle kP{75e-6, 1500.0, 9.81, 1.3, 1.8e-5};
}  // namespace

TEST(TerminalVelocity, PureStokesEvaluatorGivesStokesLaw) {
  // 3 pi mu d v = (pi/6) d^3 (rho_p - rho_g) g  =>  v = (rho_p - rho_g) g d^2 / (18 mu)
  const auto stokes = [](const cp::DragState& s) { return 3.0 * kPi * s.mu_g * s.d; };
  const double ref = (kP.rho_p - kP.rho_g) * kP.g * kP.d * kP.d / (18.0 * kP.mu_g);
  EXPECT_NEAR(cp::terminal_velocity(kP, stokes) / ref, 1.0, 1e-14);
  // without buoyancy: rho_p instead of rho_p - rho_g
  EXPECT_NEAR(cp::terminal_velocity(kP, stokes, cp::Buoyancy::excluded) / ref, kP.rho_p / (kP.rho_p - kP.rho_g),
              1e-14);
}

TEST(TerminalVelocity, PureNewtonEvaluatorGivesSquareRootLaw) {
  // 0.44 (pi/8) rho_g d^2 v^2 = (pi/6) d^3 (rho_p - rho_g) g  =>  v = sqrt(4 (rho_p-rho_g) g d / (3 0.44 rho_g))
  const auto newton = [](const cp::DragState& s) { return 0.44 * kPi / 8.0 * s.rho_g * s.d * s.d * s.slip; };
  const double ref = std::sqrt(4.0 * (kP.rho_p - kP.rho_g) * kP.g * kP.d / (3.0 * 0.44 * kP.rho_g));
  EXPECT_NEAR(cp::terminal_velocity(kP, newton) / ref, 1.0, 1e-14);
}

TEST(TerminalVelocity, WenYuBalancesBuoyantWeight) {
  const cp::DragLaw law;
  const double v = cp::terminal_velocity(kP, law);
  const double weight = kP.rho_p * kPi / 6.0 * std::pow(kP.d, 3) * kP.g * (1.0 - kP.rho_g / kP.rho_p);
  EXPECT_NEAR(cp::settling_weight(kP) / weight, 1.0, 1e-15);
  EXPECT_NEAR(law.force(cp::DragState{kP.d, 1.0, v, kP.rho_g, kP.mu_g}) / weight, 1.0, 1e-14);
  // Re ~ 1.18 here, so v lies below the Stokes value by 1/(1 + 0.15 Re^0.687) ~ 1/1.168
  const double v_stokes = weight / (3.0 * kPi * kP.mu_g * kP.d);
  const double re = kP.rho_g * v * kP.d / kP.mu_g;
  EXPECT_NEAR(v * (1.0 + 0.15 * std::pow(re, 0.687)) / v_stokes, 1.0, 1e-13);
}

TEST(TerminalVelocity, HinderedSettlingIsSlower) {
  // Stokes regime of Wen & Yu at eps: v(eps) ~ eps^2.65 v(1) only for the Stokes part; check ordering
  // and the exact balance at eps = 0.6.
  const cp::DragLaw law;
  const double v1 = cp::terminal_velocity(kP, law, cp::Buoyancy::included, 1.0);
  const double v6 = cp::terminal_velocity(kP, law, cp::Buoyancy::included, 0.6);
  EXPECT_LT(v6, v1);
  EXPECT_NEAR(law.force(cp::DragState{kP.d, 0.6, v6, kP.rho_g, kP.mu_g}) / cp::settling_weight(kP), 1.0, 1e-14);
}

TEST(TerminalVelocity, BeetstraAtDiluteLimitBalances) {
  const cp::DragLaw law{cp::DragModel::beetstra, {}, {}};
  const double v = cp::terminal_velocity(kP, law);
  EXPECT_NEAR(law.force(cp::DragState{kP.d, 1.0, v, kP.rho_g, kP.mu_g}) / cp::settling_weight(kP), 1.0, 1e-14);
}

TEST(TerminalVelocity, RejectsUnphysicalInput) {
  const cp::DragLaw law;
  auto p = kP;
  p.rho_p = 1.0;  // lighter than the gas
  EXPECT_THROW((void)cp::terminal_velocity(p, law), std::invalid_argument);
  p = kP;
  p.d = 0.0;
  EXPECT_THROW((void)cp::terminal_velocity(p, law), std::invalid_argument);
  EXPECT_THROW((void)cp::terminal_velocity(kP, law, cp::Buoyancy::included, 0.0), std::invalid_argument);
  p = kP;
  p.g = 0.0;
  EXPECT_EQ(cp::terminal_velocity(p, law), 0.0);
  // a "drag" that never grows cannot balance the weight
  const auto no_drag = [](const cp::DragState&) { return 0.0; };
  EXPECT_THROW((void)cp::terminal_velocity(kP, no_drag), cp::RootFindingError);
}
