// System 1: homogeneous cooling against the hand-derived piecewise analytic solutions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "closures/parameters.hpp"
#include "hand_reference.hpp"
#include "reproduce/ode/homogeneous_cooling.hpp"

namespace cgcm::ode {
namespace {

using test::Hand;

// Non-cohesive: T(t) = T0 / (1 + a sqrt(T0) t / 2)^2 (Haff) until T* = (a/b)^2 where
// J_g = J_c, then T* / (1 + b T* (t - t*)).
struct NonCohesiveCooling {
  double a, b, T0, Ts, ts;
  NonCohesiveCooling(const Hand& h, double phi, double T0_) : T0(T0_) {
    const double e = h.e_eff();
    a = h.a1(phi) * (1.0 - e * e);
    b = h.b1(phi) * (1.0 - e * e);
    Ts = (a / b) * (a / b);
    ts = 2.0 / a * (1.0 / std::sqrt(Ts) - 1.0 / std::sqrt(T0));
  }
  [[nodiscard]] double T(double t) const {
    if (t <= ts) {
      const double q = 1.0 + 0.5 * a * std::sqrt(T0) * t;
      return T0 / (q * q);
    }
    return Ts / (1.0 + b * Ts * (t - ts));
  }
};

void expect_positive_and_close(const CoolingResult& r, const auto& ref, double tol) {
  double worst = 0.0;
  for (const auto& s : r.samples) {
    ASSERT_GT(s.T, 0.0) << "t=" << s.t;
    worst = std::max(worst, std::abs(s.T / ref(s.t) - 1.0));
  }
  EXPECT_LT(worst, tol);
  std::printf("  max rel error %.3e over %zu samples; %s\n", worst, r.samples.size(), r.stats.summary().c_str());
}

TEST(HomogeneousCooling, HaffThenGravitationalBranchMatchesAnalytic) {
  const Hand h;
  closures::Parameters p;
  const double phi = 0.3, T0 = 1e-2;
  const NonCohesiveCooling ref(h, phi, T0);
  ASSERT_GT(ref.ts, 0.0);
  const auto t_out = geometric_times(1e-6, 1e4, 200);
  for (TForm form : {TForm::log_T, TForm::constrained}) {
    CoolingOptions o;
    o.form = form;
    if (form == TForm::constrained) o.atol = 1e-24;  // absolute on T; T falls to ~1e-9
    const CoolingResult r = integrate_cooling(p, phi, T0, t_out, o);
    ASSERT_GE(r.flag, 0);
    ASSERT_EQ(r.samples.size(), t_out.size());
    expect_positive_and_close(r, [&](double t) { return ref.T(t); }, 1e-6);
    // The min() switch is located by CVODE root finding, once, at the hand t*.
    ASSERT_EQ(r.events.size(), 1u);
    EXPECT_NEAR(r.events[0].t / ref.ts, 1.0, 1e-7);
    EXPECT_EQ(r.events[0].info[0], -1);  // (J_g - J_c)/(J_g + J_c) ~ sqrt(T) falls through 0
    EXPECT_EQ(r.stats.restarts, 1);
  }
}

TEST(HomogeneousCooling, AsymptoticExponentsAreHaffAndMinusOne) {
  const Hand h;
  closures::Parameters p;
  // A (mathematically) hot start, so that the t^-2 range spans decades before t*.
  const double phi = 0.3, T0 = 1e4;
  const NonCohesiveCooling ref(h, phi, T0);
  const double t_haff = 2.0 / (ref.a * std::sqrt(T0));  // onset of the t^-2 law
  ASSERT_GT(ref.ts, 2e4 * t_haff);
  const double t1 = 100.0 * t_haff, t2 = 0.01 * ref.ts, t3 = 1e4 * ref.ts, t4 = 1e6 * ref.ts;
  const CoolingResult r = integrate_cooling(p, phi, T0, {t1, t2, t3, t4});
  ASSERT_GE(r.flag, 0);
  const double slope_c = std::log(r.samples[1].T / r.samples[0].T) / std::log(t2 / t1);
  const double slope_g = std::log(r.samples[3].T / r.samples[2].T) / std::log(t4 / t3);
  std::printf("  slopes: %.5f (Haff, expect -2), %.5f (gravitational, expect -1)\n", slope_c, slope_g);
  EXPECT_NEAR(slope_c, -2.0, 0.02);
  EXPECT_NEAR(slope_g, -1.0, 1e-3);
}

// Cohesive (eq. 3.34 form at gammadot = 0): 1 - e_coh^2 = beta + c/T above the clamp
// T_cl = c / e_eff^2 (beta = 1 - e_eff^2, c = alpha_e F d / m), 1 below. Branches:
//   J_c:  s = sqrt(T), ds/dt = -(a1/2)(beta s^2 + c)  ->  s = sqrt(c/beta) tan(th0 - (a1/2) sqrt(beta c) t)
//   J_g:  dT/dt = -b1 T (beta T + c)  ->  T/(beta T + c) = K exp(-b1 c tau)
//   clamp (e_coh = 0, J_g): dT/dt = -b1 T^2.
// The min() switch is at T* = (a1/b1)^2, independent of e.
struct CohesiveCooling {
  double a1, b1, beta, c, T0, Ts, ts, Tcl, tcl;
  CohesiveCooling(const Hand& h, double phi, double A, double T0_) : T0(T0_) {
    a1 = h.a1(phi);
    b1 = h.b1(phi);
    const double e = h.e_eff();
    beta = 1.0 - e * e;
    c = 1e-7 * h.F_max(A) * h.d / h.mass();
    Ts = (a1 / b1) * (a1 / b1);
    Tcl = c / (e * e);
    const double k = std::sqrt(beta / c);
    ts = (std::atan(std::sqrt(T0) * k) - std::atan(std::sqrt(Ts) * k)) / (0.5 * a1 * std::sqrt(beta * c));
    // J_g branch from Ts to Tcl: tau = ln(K_s / K_cl) / (b1 c)
    tcl = ts + std::log(Kof(Ts) / Kof(Tcl)) / (b1 * c);
  }
  [[nodiscard]] double Kof(double T) const { return T / (beta * T + c); }
  [[nodiscard]] double T(double t) const {
    if (t <= ts) {
      const double k = std::sqrt(beta / c);
      const double s = std::tan(std::atan(std::sqrt(T0) * k) - 0.5 * a1 * std::sqrt(beta * c) * t) / k;
      return s * s;
    }
    if (t <= tcl) {
      const double q = Kof(Ts) * std::exp(-b1 * c * (t - ts));
      return c * q / (1.0 - beta * q);
    }
    return Tcl / (1.0 + b1 * Tcl * (t - tcl));
  }
};

TEST(HomogeneousCooling, CohesiveThroughSwitchAndRestitutionClampMatchesAnalytic) {
  const Hand h;
  for (double A : {1e-18, 4e-18}) {
    closures::Parameters p;
    p.hamaker = A;
    p.cohesive_pte_form = closures::CohesivePteForm::eq334;
    const double phi = 0.3, T0 = 1e-2;
    const CohesiveCooling ref(h, phi, A, T0);
    ASSERT_LT(ref.Tcl, ref.Ts);
    ASSERT_LT(ref.ts, ref.tcl);
    const auto t_out = geometric_times(1e-6, 1e6, 240);
    CoolingOptions o;
    o.cohesive = true;
    const CoolingResult r = integrate_cooling(p, phi, T0, t_out, o);
    ASSERT_GE(r.flag, 0);
    ASSERT_EQ(r.samples.size(), t_out.size());
    std::printf("  A=%.0e: t*=%.6e s, t_clamp=%.6e s, T_clamp=%.4e\n", A, ref.ts, ref.tcl, ref.Tcl);
    expect_positive_and_close(r, [&](double t) { return ref.T(t); }, 1e-6);
    ASSERT_EQ(r.events.size(), 2u);
    EXPECT_NEAR(r.events[0].t / ref.ts, 1.0, 1e-7);
    EXPECT_NEAR(r.events[1].t / ref.tcl, 1.0, 1e-7);
    EXPECT_EQ(r.events[1].info[1], -1);  // T falling through the clamp temperature
    EXPECT_LT(r.samples.back().T, 1e-10);  // T -> 0 stays positive
  }
}

TEST(HomogeneousCooling, SteppingOverTheKinkStaysStableAndAccurateToTolerance) {
  // The same integration with and without locating the min() kink, at rtol 1e-6: both
  // succeed; the errors and costs are printed (the kink is mild here: C0, slope ratio 1).
  const Hand h;
  closures::Parameters p;
  const NonCohesiveCooling ref(h, 0.3, 1e-2);
  const auto t_out = geometric_times(1e-6, 1e4, 200);
  CoolingOptions o;
  o.rtol = 1e-6;
  o.atol = 1e-10;
  for (bool locate : {true, false}) {
    o.locate_kinks = locate;
    const CoolingResult r = integrate_cooling(p, 0.3, 1e-2, t_out, o);
    ASSERT_GE(r.flag, 0);
    double worst = 0.0;
    for (const auto& s : r.samples) worst = std::max(worst, std::abs(s.T / ref.T(s.t) - 1.0));
    std::printf("  rtol 1e-6, locate_kinks=%d: max rel error %.3e, %s\n", locate, worst, r.stats.summary().c_str());
    EXPECT_LT(worst, 1e-3);
  }
}

}  // namespace
}  // namespace cgcm::ode
