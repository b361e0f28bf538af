// Sweep 1 reduced: dt = t_c / k. The engine's time-step rule refuses k = 5 with a clear
// message, and forced (allow_dt_above_limit) k = 5 stays stable; restitution, contact-duration and
// elastic-energy errors fall with k.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "reproduce/accuracy/capture.hpp"
#include "reproduce/accuracy/collision.hpp"
#include "reproduce/accuracy/gas.hpp"

namespace cgcm::accuracy {
namespace {

// mean |e/e_p - 1| over 4 contact-start phases (v = 0.2 m/s, Y = 1e6 Pa)
double restitution_error(double e, double k) {
  double sum = 0;
  for (int j = 0; j < 4; ++j) {
    ImpactSpec s;
    s.restitution = e;
    s.k = k;
    s.phase = j / 4.0;
    sum += std::fabs(head_on_impact(s).restitution / e - 1) / 4;
  }
  return sum;
}

TEST(TimeStep, FiveStepsPerContactIsRefusedByTheRule) {
  ImpactSpec s;
  s.k = 5;
  s.allow_dt_above_limit = false;
  try {
    (void)head_on_impact(s);
    FAIL() << "dt = t_c/5 accepted without allow_dt_above_limit";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("exceeds the stability limit"), std::string::npos) << m;
    EXPECT_NE(m.find("allow_dt_above_limit"), std::string::npos) << m;
  }
}

TEST(TimeStep, FiveStepsPerContactForcedStaysStable) {
  // forced: bounded errors of a few per cent, no blow-up (measured: e 0.9 within 2.6 %,
  // contact time -2.3 %, elastic gas energy drift 1.5e-3 over 5 collisions per particle)
  for (int j = 0; j < 4; ++j) {
    ImpactSpec s;
    s.k = 5;
    s.phase = j / 4.0;
    const ImpactResult r = head_on_impact(s);
    EXPECT_NEAR(r.restitution, 0.9, 0.04 * 0.9) << "phase " << j / 4.0;
  }
  ImpactSpec s;
  s.k = 5;
  s.restitution = 1.0;
  const ImpactResult r = head_on_impact(s);
  EXPECT_NEAR(r.contact_time / r.t_c, 1.0, 0.03);
  GasSpec g;
  g.n_side = 8;
  g.k = 5;
  const ElasticResult el = elastic_drift(g, 5);
  EXPECT_LT(el.max_drift, 0.01);
}

TEST(TimeStep, RestitutionErrorFallsWithK) {
  // e_p = 0.5 (the larger damping error; first order in dt: the damping uses the
  // half-step velocity). Measured mean errors 2.9e-2, 1.3e-2, 3.3e-3, 1.9e-3.
  double previous = 1.0;
  for (double k : {10.0, 20.0, 50.0, 100.0}) {
    const double err = restitution_error(0.5, k);
    EXPECT_LT(err, previous) << "k = " << k;
    previous = err;
  }
  EXPECT_LT(previous, 0.003) << "k = 100";
  EXPECT_LT(restitution_error(0.9, 100), 0.0005);
}

TEST(TimeStep, ContactDurationErrorIsSecondOrder) {
  double previous = 1.0, err10 = 0, err20 = 0;
  for (double k : {5.0, 10.0, 20.0, 50.0, 100.0}) {
    ImpactSpec s;
    s.restitution = 1.0;
    s.k = k;
    const ImpactResult r = head_on_impact(s);
    const double err = std::fabs(r.contact_time / r.t_c - 1);
    EXPECT_LT(err, previous) << "k = " << k;
    previous = err;
    if (k == 10) err10 = err;
    if (k == 20) err20 = err;
  }
  EXPECT_GT(err10 / err20, 3.0);  // halving dt: 4x for O(dt^2) (measured 4.0)
  EXPECT_LT(err10 / err20, 5.0);
  EXPECT_LT(previous, 1e-4) << "k = 100";
}

TEST(TimeStep, ElasticGasEnergyDriftFallsWithK) {
  // 512 spheres, phi = 0.1, e_p = 1, 5 collisions per particle; measured max drifts
  // 3.7e-4, 6.3e-5, 9.5e-6 at k = 10, 20, 50
  GasSpec g;
  g.n_side = 8;
  double previous = 1.0;
  for (double k : {10.0, 20.0, 50.0}) {
    g.k = k;
    const double drift = elastic_drift(g, 5).max_drift;
    EXPECT_LT(drift, 0.5 * previous) << "k = " << k;
    previous = drift;
  }
  EXPECT_LT(previous, 3e-5) << "k = 50";
}

}  // namespace
// The engine's default step (dem::default_safety) keeps cohesive impacts of the modified model
// (eq. 2.10, Y^S = 1e6, Bo* = 960 and 3840) where the step of softening_capture.csv,
// t_c(v_c^EB)/50, puts them: the capture speed within the 1 % bisection bracket, e_coh at
// 1.25-8 v_c within 0.005 (measured over 16 phases: 0.0014 and 0.0023; timestep_cohesive.csv).
TEST(TimeStep, CohesiveImpactsAtTheDefaultStep) {
  for (double a : {1e-18, 4e-18}) {
    CaptureSpec probe;
    probe.youngs = 1e6;
    probe.cohesion = {cgcm::dem::CohesionModel::modified, a};
    const double dt_ref = pair_contact_time(1e6, capture_dt_speed(probe)) / 50.0;
    const double dt = automatic_step(1e6, cgcm::dem::default_safety);
    EXPECT_GT(dt, 1.5 * dt_ref) << "the default step is the coarser one";
    const double v_ref = cohesive_at_step(1e6, a, dt_ref, {}, 1).capture.speed;
    const std::vector<double> speeds = {1.25 * v_ref, 2.0 * v_ref, 8.0 * v_ref};
    const CohesiveAtStep ref = cohesive_at_step(1e6, a, dt_ref, speeds, 8);
    const CohesiveAtStep def = cohesive_at_step(1e6, a, dt, speeds, 8);
    EXPECT_NEAR(def.capture.speed / ref.capture.speed, 1.0, 0.011) << "A = " << a;
    for (std::size_t i = 0; i < speeds.size(); ++i)
      EXPECT_NEAR(def.e_coh[i], ref.e_coh[i], 0.005) << "A = " << a << ", v = " << speeds[i];
  }
}

}  // namespace cgcm::accuracy
