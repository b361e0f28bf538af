// System 3: uniform compaction / dilation at imposed div u_s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "closures/parameters.hpp"
#include "hand_reference.hpp"
#include "reproduce/ode/compaction_dilation.hpp"

namespace cgcm::ode {
namespace {

// Elastic, frictionless particles (e_p = 1, mu_p = 0): e_eff = 1, J_coll = 0, eta = 1. Then
//   (3/2) rho phi dT/dt = -rho H(phi) T D + C_b(phi) sqrt(T) D^2,
//   H = phi (1 + 4 phi g0), C_b = alpha 8/(3 sqrt pi) phi^2 g0 rho d,
// and s = sqrt(T) obeys the LINEAR equation
//   ds/dt = -(1 + 4 phi g0)/3 D s + alpha 8/(9 sqrt pi) phi g0 d D^2,   phi = phi0 exp(-D t).
// Reference: that equation by classical RK4 with a fixed small step (an independent method).
double hand_sqrtT(double phi0, double T0, double D, double alpha, double t_end, int n) {
  test::Hand h;
  h.e_p = 1.0;
  h.mu_p = 0.0;
  auto f = [&](double t, double s) {
    const double phi = phi0 * std::exp(-D * t);
    const double G = h.g0(phi);
    return -(1.0 + 4.0 * phi * G) / 3.0 * D * s + alpha * 8.0 / (9.0 * test::kSqrtPi) * phi * G * h.d * D * D;
  };
  double s = std::sqrt(T0), t = 0.0;
  const double dt = t_end / n;
  for (int i = 0; i < n; ++i, t += dt) {
    const double k1 = f(t, s), k2 = f(t + dt / 2, s + dt / 2 * k1), k3 = f(t + dt / 2, s + dt / 2 * k2),
                 k4 = f(t + dt, s + dt * k3);
    s += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return s;
}

TEST(CompactionDilation, ElasticCaseMatchesHandLinearEquationBothSignsAndAsymmetry) {
  closures::Parameters p;
  p.e_p = 1.0;
  p.mu_p = 0.0;
  const double phi0 = 0.3, T0 = 1e-4, rate = 50.0;  // D d / sqrt(T0) = 0.375
  const double t_end = 0.01;                       // phi: 0.3 -> 0.495 (com) / 0.182 (dil)
  for (double D : {-rate, rate}) {
    const double alpha = D < 0 ? p.alpha_mub_com : p.alpha_mub_dil;
    CompactionOptions o;
    o.rtol = 1e-12;
    o.atol = 1e-16;
    const CompactionResult r = integrate_compaction(p, phi0, T0, D, {t_end}, o);
    ASSERT_GE(r.flag, 0) << Cvode::flag_name(r.flag);
    ASSERT_EQ(r.samples.size(), 1u);
    const double s_ref = hand_sqrtT(phi0, T0, D, alpha, t_end, 20000);
    EXPECT_NEAR(r.samples[0].phi / (phi0 * std::exp(-D * t_end)), 1.0, 1e-9);
    EXPECT_NEAR(std::sqrt(r.samples[0].T) / s_ref, 1.0, 1e-8) << "D=" << D;
    // With alpha of the other sign the answer is measurably different: the asymmetry is used.
    const double s_other = hand_sqrtT(phi0, T0, D, D < 0 ? p.alpha_mub_dil : p.alpha_mub_com, t_end, 20000);
    EXPECT_GT(std::abs(s_other / s_ref - 1.0), 1e-3);
    std::printf("  D=%+.0f: phi=%.4f T=%.6e (hand %.6e; with the other alpha %.6e) %s\n", D, r.samples[0].phi,
                r.samples[0].T, s_ref * s_ref, s_other * s_other, r.stats.summary().c_str());
  }
}

TEST(CompactionDilation, ConstrainedFormAgreesWithLogForm) {
  closures::Parameters p;
  CompactionOptions o;
  o.form = TForm::constrained;
  o.atol = 1e-20;
  for (double D : {-20.0, 20.0}) {
    const auto a = integrate_compaction(p, 0.3, 1e-3, D, {0.005, 0.01});
    const auto b = integrate_compaction(p, 0.3, 1e-3, D, {0.005, 0.01}, o);
    ASSERT_GE(a.flag, 0);
    ASSERT_GE(b.flag, 0);
    EXPECT_NEAR(b.samples[1].T / a.samples[1].T, 1.0, 1e-7);
  }
}

TEST(CompactionDilation, CompactionTowardsJammingIsStiffButStable) {
  // Slow compaction to phi_stop = 0.605 next to phi_c = 0.61: g0 ~ 1e5, T relaxes on
  // microseconds while phi moves on seconds. BDF with root-stopped run; T stays > 0.
  closures::Parameters p;
  CompactionOptions o;
  o.phi_stop = 0.605;
  const auto t_out = geometric_times(1e-6, 10.0, 60);
  const CompactionResult r = integrate_compaction(p, 0.55, 1e-2, -0.2, t_out, o);
  ASSERT_GE(r.flag, 0) << Cvode::flag_name(r.flag);
  ASSERT_TRUE(r.stopped);
  EXPECT_NEAR(r.samples.back().phi, 0.605, 1e-9);
  EXPECT_NEAR(r.events.back().t, std::log(0.605 / 0.55) / 0.2, 1e-8);
  for (const auto& s : r.samples) ASSERT_GT(s.T, 0.0);
  std::printf("  stopped at t=%.6f phi=%.6f T=%.3e, %zu events; %s\n", r.events.back().t, r.samples.back().phi,
              r.samples.back().T, r.events.size(), r.stats.summary().c_str());
  EXPECT_LT(r.stats.steps, 5000);
}

TEST(CompactionDilation, DilationCoolsOntoTheJcollFloorAndRestarts) {
  // J_0 + J_u D < 0 for D > (4/(sqrt(pi) alpha_Ju)) sqrt(T)/d = 0.645 sqrt(T)/d: the closures
  // floor J_coll,c at 0 (errata #20). D = 100 1/s, T0 = 1e-3: D d/sqrt(T0) = 0.24 at the
  // start; pressure work and collisions cool the gas until sqrt(T) = D d/0.645 (T = 1.35e-4),
  // where CVODE locates the floor and restarts.
  closures::Parameters p;
  const CompactionResult r = integrate_compaction(p, 0.3, 1e-3, 100.0, geometric_times(1e-6, 0.05, 40));
  ASSERT_GE(r.flag, 0);
  for (const auto& s : r.samples) ASSERT_GT(s.T, 0.0);
  bool floor_hit = false;
  for (const auto& e : r.events) {
    if (e.info[1] == -1) {
      floor_hit = true;
      const double T = std::exp(e.y[1]);
      const double ratio = 100.0 * p.d / std::sqrt(T);
      EXPECT_NEAR(ratio, 4.0 / (test::kSqrtPi * 3.5), 1e-8);  // hand: J_0 + J_u D = 0
    }
  }
  EXPECT_TRUE(floor_hit);
  std::printf("  final phi=%.4f T=%.3e events=%zu %s\n", r.samples.back().phi, r.samples.back().T, r.events.size(),
              r.stats.summary().c_str());
}

}  // namespace
}  // namespace cgcm::ode
