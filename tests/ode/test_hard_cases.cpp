// Hard cases of issue 7: phi near/above phi_c (stiff), T -> 0, gammadot = 0 with a yield
// stress; BDF vs explicit RK on the stiff near-jamming case; solver flags are asserted.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "closures/parameters.hpp"
#include "hand_reference.hpp"
#include "reproduce/ode/homogeneous_cooling.hpp"
#include "reproduce/ode/homogeneous_shear.hpp"
#include "reproduce/ode/sundials.hpp"

namespace cgcm::ode {
namespace {

Rhs near_jamming_shear(const closures::Parameters& p, double phi, double gd) {
  return [&p, phi, gd](double, const double* y, double* yd) {
    const double T = std::exp(y[0]);
    yd[0] = shear_dTdt(p, phi, T, gd, ShearModel::non_cohesive) / T;
  };
}

TEST(HardCases, NearJammingShearIsStiffBdfTakesFarFewerStepsThanErk) {
  const closures::Parameters p;
  const double phi = 0.6099, gd = 10.0, t_end = 1.0;  // phi_c - jamming_margin: g0 ~ 2e5
  const BalanceRoot ss = steady_by_kinsol(p, phi, gd, ShearModel::non_cohesive, 1e-6);
  ASSERT_GE(ss.kinsol_flag, 0);
  Context ctx;
  CvodeOptions co;
  co.rtol = 1e-6;
  co.atol = {1e-9};
  Cvode bdf(ctx, near_jamming_shear(p, phi, gd), 0.0, {std::log(1e-2)}, co);
  ASSERT_GE(bdf.advance(t_end), 0);
  ErkOptions eo;
  eo.rtol = 1e-6;
  eo.atol = 1e-9;
  Erk erk(ctx, near_jamming_shear(p, phi, gd), 0.0, {std::log(1e-2)}, eo);
  ASSERT_GE(erk.advance(t_end), 0);
  const SolverStats b = bdf.stats(), e = erk.stats();
  std::printf("  BDF: %s\n  ERK: %s\n", b.summary().c_str(), e.summary().c_str());
  EXPECT_NEAR(std::exp(bdf.y()[0]) / ss.T, 1.0, 1e-5);
  EXPECT_NEAR(std::exp(erk.y()[0]) / ss.T, 1.0, 1e-5);
  EXPECT_GT(e.steps, 50 * b.steps);      // stability-limited explicit steps
  EXPECT_GT(e.total_rhs(), 50 * b.total_rhs());
}

TEST(HardCases, PhiAtAndAboveJammingIsCappedAndIntegrates) {
  const closures::Parameters p;  // JammingRule::cap
  const SteadyState at_cap = steady_by_cvode(p, 0.6099, 100.0, ShearModel::non_cohesive, 1e-2);
  ASSERT_GE(at_cap.flag, 0);
  ASSERT_TRUE(at_cap.converged);
  for (double phi : {0.61, 0.62}) {
    const SteadyState s = steady_by_cvode(p, phi, 100.0, ShearModel::non_cohesive, 1e-2);
    ASSERT_GE(s.flag, 0);
    ASSERT_TRUE(s.converged);
    // The closures evaluate at the cap; only the 1/phi of the PTE capacity differs.
    EXPECT_NEAR(s.T / at_cap.T, 1.0, 1e-8);
    std::printf("  phi=%.4f T=%.6e %s\n", phi, s.T, s.stats.summary().c_str());
  }
}

TEST(HardCases, TemperatureToZeroStaysPositiveAndOnTheAnalyticT2Branch) {
  const test::Hand h;
  const closures::Parameters p;
  const double phi = 0.3, T0 = 1e-2;
  const double e = h.e_eff();
  const double a = h.a1(phi) * (1 - e * e), b = h.b1(phi) * (1 - e * e), Ts = (a / b) * (a / b);
  const double ts = 2.0 / a * (1.0 / std::sqrt(Ts) - 1.0 / std::sqrt(T0));
  for (TForm form : {TForm::log_T, TForm::constrained}) {
    CoolingOptions o;
    o.form = form;
    if (form == TForm::constrained) o.atol = 1e-40;
    const CoolingResult r = integrate_cooling(p, phi, T0, {1e6, 1e9, 1e12}, o);
    ASSERT_GE(r.flag, 0) << Cvode::flag_name(r.flag);
    for (const auto& s : r.samples) {
      ASSERT_GT(s.T, 0.0);
      EXPECT_NEAR(s.T / (Ts / (1.0 + b * Ts * (s.t - ts))), 1.0, 1e-6) << "t=" << s.t;
    }
    std::printf("  %s: T(1e12 s) = %.4e; %s\n", form == TForm::log_T ? "log T" : "T>0 constraint", r.samples.back().T,
                r.stats.summary().c_str());
  }
}

TEST(HardCases, ZeroShearWithYieldStressCoolsToZeroBothForms) {
  // gammadot = 0 with cohesion: no production; T decays through the min() switch and the
  // e_coh clamp towards 0.
  //   eq334:  D = J_coll,g(e_coh = 0) ~ T^2 at the end: T ~ 1/t, never 0.
  //   table2: D also has alpha_coh3 tau_y W(x)/x sqrt(T)/d with W(x)/x -> 1: at small T
  //           dT/dt -> -k sqrt(T), k = 2 alpha_coh3 tau_y / (3 rho_s phi d): sqrt(T) falls
  //           linearly, slope -k/2, and T reaches 0 in finite time (ln T -> -inf). The run
  //           stops at T_stop by root finding.
  const test::Hand h;
  const double phi = 0.3, A = 1e-18;
  for (auto form : {closures::CohesivePteForm::table2, closures::CohesivePteForm::eq334}) {
    closures::Parameters p;
    p.hamaker = A;
    p.cohesive_pte_form = form;
    CoolingOptions o;
    o.cohesive = true;
    o.T_stop = 1e-30;
    const CoolingResult r = integrate_cooling(p, phi, 1e-2, geometric_times(1e-6, 1e8, 400), o);
    ASSERT_GE(r.flag, 0) << Cvode::flag_name(r.flag);
    double prev = 1.0;
    for (const auto& s : r.samples) {
      ASSERT_GT(s.T, 0.0);
      ASSERT_LE(s.T, prev);
      prev = s.T;
    }
    EXPECT_GE(r.events.size(), 2u);  // min() switch and e_coh clamp located
    std::printf("  %s: last sample t=%.6e s T=%.3e, %zu events, stopped=%d; %s\n",
                form == closures::CohesivePteForm::table2 ? "table2" : "eq334", r.samples.back().t, r.samples.back().T,
                r.events.size(), r.stopped ? 1 : 0, r.stats.summary().c_str());
    if (form == closures::CohesivePteForm::eq334) {
      EXPECT_FALSE(r.stopped);
      continue;
    }
    ASSERT_TRUE(r.stopped);
    const double k = 2.0 * 1.2 * h.tau_y(phi, A) / (3.0 * h.rho * phi * h.d);
    // Time from T1 = 1e-14 to T2 = 1e-30 (both << T_clamp, W(x)/x = 1 - O(1e-9), J_g/yield
    // term ~ 1e-15): hand 2 (sqrt(T1) - sqrt(T2)) / k. The two runs share the trajectory up to
    // the first stop.
    CoolingOptions o1 = o;
    o1.T_stop = 1e-14;
    const CoolingResult r1 = integrate_cooling(p, phi, 1e-2, geometric_times(1e-6, 1e8, 400), o1);
    ASSERT_GE(r1.flag, 0);
    ASSERT_TRUE(r1.stopped);
    const double dt_num = r.events.back().t - r1.events.back().t;
    const double dt_hand = 2.0 * (1e-7 - 1e-15) / k;
    std::printf("  table2 finite-time extinction: t(T=1e-14) = %.12e s, t(T=1e-30) = %.12e s, difference %.6e s "
                "(hand %.6e s)\n", r1.events.back().t, r.events.back().t, dt_num, dt_hand);
    EXPECT_NEAR(dt_num / dt_hand, 1.0, 1e-4);
  }
}

TEST(HardCases, SolverFailureIsReportedAsANegativeFlag) {
  const closures::Parameters p;
  Context ctx;
  CvodeOptions co;
  co.max_steps = 5;
  Cvode cv(ctx, near_jamming_shear(p, 0.6099, 10.0), 0.0, {std::log(1e-2)}, co);
  const int flag = cv.advance(1.0);
  EXPECT_LT(flag, 0);
  EXPECT_EQ(Cvode::flag_name(flag), "CV_TOO_MUCH_WORK");
}

}  // namespace
}  // namespace cgcm::ode
