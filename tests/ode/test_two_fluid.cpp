// System 4: 0-D two-fluid suspension with the solver's drag laws.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "closures/parameters.hpp"
#include "reproduce/ode/integrate.hpp"
#include "reproduce/ode/two_fluid_0d.hpp"
#include "solver/physics/terminal_velocity.hpp"

namespace cgcm::ode {
namespace {

// Hand Wen & Yu (Gidaspow form): beta = (3/4) C_d eps phi rho_g |w| eps^-2.65 / d,
// C_d = 24/Re (1 + 0.15 Re^0.687), Re = eps rho_g |w| d / mu_g (Re < 1000).
double hand_wen_yu_beta(const TwoFluidParams& tp, double w) {
  const double eps = 1.0 - tp.phi;
  const double re = eps * tp.rho_g * w * tp.d / tp.mu_g;
  const double cd = 24.0 / re * (1.0 + 0.15 * std::pow(re, 0.687));
  return 0.75 * cd * eps * tp.phi * tp.rho_g * w * std::pow(eps, -2.65) / tp.d;
}

// Hand single-particle terminal velocity with buoyancy, Wen & Yu at eps = 1, by bisection:
//   3 pi mu d v (1 + 0.15 Re^0.687) = (pi d^3/6)(rho_p - rho_g) g.
double hand_terminal_velocity(const TwoFluidParams& tp) {
  const double W = M_PI * tp.d * tp.d * tp.d / 6.0 * (tp.rho_p - tp.rho_g) * tp.g;
  auto F = [&](double v) {
    const double re = tp.rho_g * v * tp.d / tp.mu_g;
    return 3.0 * M_PI * tp.mu_g * tp.d * v * (1.0 + 0.15 * std::pow(re, 0.687)) - W;
  };
  double lo = 0.0, hi = 100.0;
  for (int i = 0; i < 200; ++i) (F(0.5 * (lo + hi)) > 0.0 ? hi : lo) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

TEST(TwoFluid0D, DiluteLimitReproducesTable1TerminalVelocity) {
  const closures::Parameters p;  // d = 75 um, g = 9.81, rho_g = 1.3, mu_g = 1.8e-5
  const TwoFluidParams tp = TwoFluidParams::from(p, 1e-9);
  const double tau_st = tp.rho_p * tp.d * tp.d / (18.0 * tp.mu_g);
  const TwoFluidResult r = integrate_two_fluid(tp, {40.0 * tau_st});
  ASSERT_GE(r.flag, 0) << Cvode::flag_name(r.flag);
  const double w = r.samples.back().slip;
  const KinsolResult ks = two_fluid_steady_slip(tp);
  ASSERT_TRUE(ks.ok()) << ks.flag_name();
  const double v_hand = hand_terminal_velocity(tp);
  physics::SettlingParticle sp{tp.d, tp.rho_p, tp.g, tp.rho_g, tp.mu_g};
  const double v_solver = physics::terminal_velocity(sp);
  std::printf("  slip CVODE %.9f, KINSOL %.9f, hand %.9f, solver terminal_velocity %.9f m/s (Table 1: 0.219)\n", w,
              ks.u[0], v_hand, v_solver);
  std::printf("  %s | KINSOL iters %ld\n", r.stats.summary().c_str(), ks.stats.newton_iters);
  EXPECT_NEAR(w / ks.u[0], 1.0, 1e-9);
  EXPECT_NEAR(w / v_hand, 1.0, 1e-7);  // phi = 1e-9 moves it by ~3e-9
  EXPECT_NEAR(w / v_solver, 1.0, 1e-7);
  EXPECT_NEAR(w / 0.219, 1.0, 3e-3);  // errata #15: within 0.3 %
  // Mixture momentum phi rho_p v + eps rho_g u = 0 from rest: w = -v (1 + phi rho_p/(eps rho_g)).
  EXPECT_NEAR(-r.samples.back().v / w * (1.0 + 1e-9 * tp.rho_p / ((1.0 - 1e-9) * tp.rho_g)), 1.0, 1e-10);
}

// Late-time decay of (w_ss - w) ~ exp(-t/tau): tau from two late samples against the hand
// linearisation tau = tau_St / (1 + 0.15 * 1.687 Re_t^0.687) (phi -> 0, Wen & Yu).
double measured_tau(const TwoFluidParams& tp, double w_ss, double t1, double t2) {
  const TwoFluidResult r = integrate_two_fluid(tp, {t1, t2}, 1e-12, 1e-18);
  EXPECT_GE(r.flag, 0);
  return (t2 - t1) / std::log((w_ss - r.samples[0].slip) / (w_ss - r.samples[1].slip));
}

TEST(TwoFluid0D, RelaxationTimeIsStokesTimeCorrectedForFiniteRe) {
  for (double g : {9.81, 1e-3}) {
    closures::Parameters p;
    p.g = g;
    const TwoFluidParams tp = TwoFluidParams::from(p, 1e-9);
    const double tau_st = tp.rho_p * tp.d * tp.d / (18.0 * tp.mu_g);
    const double v_t = hand_terminal_velocity(tp);
    const double re_t = tp.rho_g * v_t * tp.d / tp.mu_g;
    const double tau_hand = tau_st / (1.0 + 0.15 * 1.687 * std::pow(re_t, 0.687));
    const double tau = measured_tau(tp, two_fluid_steady_slip(tp).u[0], 8.0 * tau_st, 12.0 * tau_st);
    std::printf("  g=%.2e: Re_t=%.4g tau_St=%.6f s (Table 1: 0.026) tau measured %.6f, hand %.6f\n", g, re_t, tau_st,
                tau, tau_hand);
    EXPECT_NEAR(tau / tau_hand, 1.0, 2e-3);
    if (g < 1.0) {
      EXPECT_NEAR(tau / tau_st, 1.0, 3e-3);  // Stokes limit: tau -> tau_p^St
    }
  }
  EXPECT_NEAR(1500.0 * 75e-6 * 75e-6 / (18.0 * 1.8e-5) / 0.026, 1.0, 2e-3);
}

TEST(TwoFluid0D, DenseSuspensionRelaxesToSteadySlipBothDragLaws) {
  const closures::Parameters p;
  for (auto model : {physics::DragModel::wen_yu, physics::DragModel::beetstra}) {
    for (double phi : {0.01, 0.1, 0.3, 0.5}) {
      const TwoFluidParams tp = TwoFluidParams::from(p, phi, model);
      const KinsolResult ks = two_fluid_steady_slip(tp);
      ASSERT_TRUE(ks.ok()) << ks.flag_name();
      const double w_ss = ks.u[0];
      const double tau = two_fluid_relaxation_time(tp, w_ss);
      const auto t_out = geometric_times(1e-6 * tau, 60.0 * tau, 30);
      const TwoFluidResult r = integrate_two_fluid(tp, t_out);
      ASSERT_GE(r.flag, 0) << Cvode::flag_name(r.flag);
      EXPECT_NEAR(r.samples.back().slip / w_ss, 1.0, 1e-8);
      // Mixture momentum is conserved (starts at rest).
      const double mom = phi * tp.rho_p * r.samples.back().v + (1.0 - phi) * tp.rho_g * r.samples.back().u;
      EXPECT_LT(std::abs(mom), 1e-9 * phi * tp.rho_p * w_ss);
      if (model == physics::DragModel::wen_yu) {
        const double drive = phi * (1.0 - phi) * (tp.rho_p - tp.rho_g) * tp.g;
        EXPECT_NEAR(hand_wen_yu_beta(tp, w_ss) * w_ss / drive, 1.0, 1e-10);
      }
      std::printf("  %s phi=%.2f: steady slip %.6f m/s, tau %.3e s; %s\n", model == physics::DragModel::wen_yu ? "WenYu   " : "Beetstra",
                  phi, w_ss, tau, r.stats.summary().c_str());
    }
  }
}

}  // namespace
}  // namespace cgcm::ode
