// Energy conservation through an elastic contact: e_p = 1 (damping beta = 0), no
// cohesion, no gravity, frictionless, two particles of different materials and radii
// approaching head-on and obliquely. At the end of every step (positions and full-step
// velocities of velocity Verlet)
//     E = sum (m v^2/2 + I omega^2/2) + (8/15) Y* sqrt(r*) delta^{5/2}
// (HertzNormal::elastic_energy) must equal its initial value. The error is measured
// against the energy that passes through the spring, m* v_n^2 / 2 (v_n: normal approach
// speed), not against the total, which the centre-of-mass motion, the tangential
// relative motion and the spin would inflate.
//
// Frictionless only: the Mindlin part has no energy expression. Its stiffness
// 8 G* sqrt(r* delta) changes with the overlap while the displacement t_ij is integrated
// incrementally (and kept at its length when turned into the new tangent plane), so
// -8 G* sqrt(r* delta) t_ij is not the gradient of any function of (delta, t_ij): the
// candidate (1/2) 8 G* sqrt(r* delta) |t_ij|^2 changes by more than the work of the
// tangential force whenever delta changes with the spring loaded, and what is left in it
// vanishes without doing work as the stiffness goes to zero at separation. Measured in
// StickingMindlinSpringIsNotConservative: an e_p = 1 sticking impact loses 2-9 % of
// m* v_n^2/2, independent of dt and of mu_p.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>

#include "solver/dem/hertz_mindlin.hpp"
#include "solver/dem/observables.hpp"
#include "solver/dem/system.hpp"
#include "solver/dem/time_step.hpp"

namespace cgcm::dem {
namespace {

struct Collision {
  Material mat_a, mat_b;
  double r_a, r_b;
  double v_rel;             // relative speed [m/s] (along the approach direction)
  double impact_parameter;  // offset of the approach lines / (r_a + r_b); 0 = head-on
  double dt_over_tc;        // > 0: dt = dt_over_tc t_c(v_n); 0: the default step at max_impact_speed = v_n
  double phase = 0.0;       // initial gap lengthened by phase * v_rel * dt: where in a step the contact begins
  bool friction = false;    // Mindlin on (materials with mu_p > 0): E includes (1/2) 8 G* sqrt(r* delta) |t|^2
};

struct Measured {
  double max_error = 0.0;    // max over the steps of |E - E0| / (m* v_n^2 / 2)
  double final_error = 0.0;  // the same after separation
  double final_change = 0.0;  // signed
  double dt_over_tc = 0.0;   // the step used, in units of the Hertz contact time at v_n
  std::size_t contact_steps = 0;
  double max_overlap = 0.0;  // / (r_a + r_b)
};

constexpr Material soft{1e6, 0.42, 1.0, 0.0, 1500};
constexpr Material stiff{5e6, 0.3, 1.0, 0.0, 2500};

Measured collide(const Collision& k) {
  const double sum = k.r_a + k.r_b;
  const double vol_a = 4.0 / 3.0 * std::numbers::pi * k.r_a * k.r_a * k.r_a;
  const double vol_b = 4.0 / 3.0 * std::numbers::pi * k.r_b * k.r_b * k.r_b;
  const double m_a = k.mat_a.density * vol_a, m_b = k.mat_b.density * vol_b;
  const double m_eff = m_a * m_b / (m_a + m_b), r_eff = k.r_a * k.r_b / sum;
  const PairConstants pc = pair_constants(k.mat_a, k.mat_b);
  const double v_n = k.v_rel * std::sqrt(1.0 - k.impact_parameter * k.impact_parameter);
  const double tc = hertz_contact_time(pc.y_eff, r_eff, m_eff, v_n);

  // approach along a direction off the axes, offset perpendicular to it, drifting centre
  // of mass and spinning particles (neither may change the energy balance)
  const Vec3 u = (1.0 / std::sqrt(1.0 + 0.09 + 0.04)) * Vec3{1.0, 0.3, -0.2};
  const Vec3 w0 = cross(u, Vec3{0, 0, 1});
  const Vec3 w = (1.0 / norm(w0)) * w0;
  const double d_max = 2.0 * std::max(k.r_a, k.r_b);
  SystemConfig c;
  c.box.length = {20 * d_max, 20 * d_max, 20 * d_max};
  c.materials = {k.mat_a, k.mat_b};
  c.effects = {k.friction, true, CohesionModel::none};
  c.max_impact_speed = v_n;
  if (k.dt_over_tc > 0.0) {
    c.dt = k.dt_over_tc * tc;
    c.allow_dt_above_limit = true;  // the coarse steps are above the default limit on purpose
  }
  const Vec3 centre{10 * d_max, 10 * d_max, 10 * d_max};
  const double dt = k.dt_over_tc > 0.0
                        ? k.dt_over_tc * tc
                        : time_step_limit(MaterialTable(c.materials), std::min(k.r_a, k.r_b), v_n, c.safety).recommended;
  const double along =
      std::sqrt(sum * sum - std::pow(k.impact_parameter * sum, 2)) + 0.01 * sum + k.phase * k.v_rel * dt;
  const Vec3 v_cm{0.03, -0.02, 0.01};
  Particles p;
  p.add(centre - (0.5 * along) * u, v_cm + (m_b / (m_a + m_b) * k.v_rel) * u, k.r_a, k.mat_a.density, 0, 7,
        {300, -200, 100});
  p.add(centre + (0.5 * along) * u + (k.impact_parameter * sum) * w, v_cm - (m_a / (m_a + m_b) * k.v_rel) * u,
        k.r_b, k.mat_b.density, 1, 11, {-150, 50, 400});
  System s(c, std::move(p));
  EXPECT_DOUBLE_EQ(s.dt(), dt);

  const auto energy = [&](double& overlap) {
    const Particles& q = s.particles();
    overlap = sum - norm(s.box().minimum_image(q.x[0], q.x[1]));
    double el = overlap > 0.0 ? HertzNormal::elastic_energy(pc, overlap, r_eff) : 0.0;
    if (k.friction && overlap > 0.0)
      el += 0.5 * 8.0 * pc.g_eff * std::sqrt(r_eff * overlap) * norm2(s.history().find(q, s.neighbours(), 7, 11));
    return kinetic_energy(q, true) + el;
  };
  double overlap = 0.0;
  const double e0 = energy(overlap);
  const double scale = 0.5 * m_eff * v_n * v_n;
  Measured out;
  out.dt_over_tc = s.dt() / tc;
  bool touched = false;
  for (std::size_t step = 0; step < 100000; ++step) {
    s.step();
    const double e = energy(overlap);
    out.max_error = std::max(out.max_error, std::fabs(e - e0) / scale);
    if (overlap > 0.0) {
      touched = true;
      ++out.contact_steps;
      out.max_overlap = std::max(out.max_overlap, overlap / sum);
    } else if (touched) {
      out.final_error = std::fabs(e - e0) / scale;
      out.final_change = (e - e0) / scale;
      break;
    }
  }
  EXPECT_TRUE(touched);
  EXPECT_GT(out.final_error + out.max_error, 0.0);  // a step that changes nothing would pass trivially
  return out;
}

void print(const char* what, const Measured& m) {
  std::printf("[ energy  ] %-28s dt = t_c/%-6.1f %4zu contact steps, max overlap %.3f %%: max |dE| %.3e, after %.3e (%+.4e)"
              " (of m* v_n^2/2)\n",
              what, 1.0 / m.dt_over_tc, m.contact_steps, 100 * m.max_overlap, m.max_error, m.final_error, m.final_change);
}

const Collision head_on{soft, stiff, 37.5e-6, 30e-6, 0.2, 0.0, 0.0};
Collision with(Collision k, double impact_parameter, double dt_over_tc, double phase = 0.0) {
  k.impact_parameter = impact_parameter;
  k.dt_over_tc = dt_over_tc;
  k.phase = phase;
  return k;
}

// Where in a step the contact begins changes the error: the worst case (and the mean of
// the signed change after the impact) over n evenly spaced entry phases.
struct OverPhases {
  double max_error = 0.0, max_final = 0.0, mean_final_change = 0.0, dt_over_tc = 0.0;
};
OverPhases over_phases(const char* what, Collision k, int n) {
  OverPhases o;
  for (int i = 0; i < n; ++i) {
    k.phase = static_cast<double>(i) / n;
    const Measured m = collide(k);
    o.max_error = std::max(o.max_error, m.max_error);
    o.max_final = std::max(o.max_final, m.final_error);
    o.mean_final_change += m.final_change / n;
    o.dt_over_tc = m.dt_over_tc;
  }
  std::printf("[ energy  ] %-28s dt = t_c/%-6.1f over %d entry phases: max |dE| %.3e, after: max %.3e, mean %+.2e\n",
              what, 1.0 / o.dt_over_tc, n, o.max_error, o.max_final, o.mean_final_change);
  return o;
}

// Velocity Verlet's energy error inside a Hertz contact is of second order in dt,
// ~1.4 (dt/t_c)^2 of the exchanged energy, so one in a million needs dt ~ t_c/1500
// (at t_c/50 it is 5-6e-4, see below). Measured: max 6.6e-7 head-on, 6.6e-7 oblique;
// after the impact below 2e-8.
TEST(ElasticContact, FrictionlessConservesEnergyToOneInAMillionAtEveryStep) {
  for (double b : {0.0, 0.6}) {
    const OverPhases o = over_phases(b == 0.0 ? "head-on" : "oblique b = 0.6", with(head_on, b, 1.0 / 1500), 4);
    EXPECT_LE(o.max_error, 1e-6) << "impact parameter " << b;
    EXPECT_LE(o.max_final, 3e-8) << "impact parameter " << b;
  }
}

// Measured at phase 0: head-on 5.32e-4 (t_c/50) and 1.37e-4 (t_c/100), ratio 3.88;
// oblique 6.03e-4 and 1.47e-4, ratio 4.10. Worst over 8 phases at t_c/50: 6.4e-4.
TEST(ElasticContact, EnergyErrorIsSecondOrderInDt) {
  for (double b : {0.0, 0.6}) {
    const Measured coarse = collide(with(head_on, b, 1.0 / 50));
    const Measured fine = collide(with(head_on, b, 1.0 / 100));
    print("t_c/50", coarse);
    print("t_c/100", fine);
    EXPECT_NEAR(coarse.max_error / fine.max_error, 4.0, 0.3) << "impact parameter " << b;
    const OverPhases o = over_phases(b == 0.0 ? "head-on" : "oblique b = 0.6", with(head_on, b, 1.0 / 50), 8);
    EXPECT_LE(o.max_error, 7e-4) << "impact parameter " << b;
    EXPECT_GE(o.max_error, 4.5e-4) << "impact parameter " << b;  // not much better either: the measure works
  }
}

// At the step the code picks by default (dem::default_safety = 1 of min(t_c/10, 0.2 t_R) at
// max_impact_speed = the actual normal impact speed, i.e. every impact at the largest speed
// the scene allows; slower impacts get a larger t_c/dt):
//  * one material, d = 75 um, Y = 1 MPa, 1 m/s: Hertz-limited, t_c/10 (the coarsest
//    default); the error inside the contact reaches 1.75e-2 of m* v_n^2/2 and each
//    impact changes the energy by up to 5.1e-3, with a sign that depends on the entry
//    phase: the mean over 8 phases is +8e-5, 1.6 % of the worst case, i.e. an elastic gas
//    at this step random-walks by ~5e-3 per impact with little systematic heating (at
//    safety 0.5, t_c/20: 4.2e-3, 8.2e-4 and +8e-6; second order: 4x per halving).
//  * the two-material pair at 0.2 m/s: Rayleigh-limited, t_c/23 head-on (t_c/24 at
//    impact parameter 0.6); 3.1e-3 (2.8e-3) inside, up to 6.1e-4 per impact.
TEST(ElasticContact, DefaultStep) {
  const Collision mono{soft, soft, 37.5e-6, 37.5e-6, 1.0, 0.0, 0.0};
  const OverPhases m = over_phases("one material, 1 m/s", mono, 8);
  EXPECT_NEAR(m.dt_over_tc, 1.0 / 10, 0.001);
  EXPECT_LE(m.max_error, 1.9e-2);
  EXPECT_LE(m.max_final, 5.7e-3);
  EXPECT_LE(std::fabs(m.mean_final_change), 9.5e-5);
  const OverPhases h = over_phases("two materials, 0.2 m/s", with(head_on, 0.0, 0.0), 8);
  EXPECT_NEAR(h.dt_over_tc, 1.0 / 23, 0.001);
  EXPECT_LE(h.max_error, 3.5e-3);
  EXPECT_LE(h.max_final, 6.8e-4);
  const OverPhases o = over_phases("two materials, oblique", with(head_on, 0.6, 0.0), 8);
  EXPECT_LE(o.max_error, 3.2e-3);
  EXPECT_LE(o.max_final, 6.8e-4);
}

// Why friction is left out above: with e_p = 1 and a Coulomb cap that never binds
// (mu_p = 100; 1e6 and 1e12 give the same to 2e-4), a sticking oblique impact loses
// 9.12 % (impact parameter 0.6) or 2.02 % (0.3) of m* v_n^2/2, the same at t_c/1000 and
// t_c/4000: a property of the tangential model, not of the time step. The spring
// (1/2) 8 G* sqrt(r* delta) |t|^2 is emptied by its stiffness going to zero at
// separation, not by doing work. (Pinned so that a change of the tangential law, e.g.
// a history rescaled on unloading, shows up here and the comment gets updated.)
TEST(ElasticContact, StickingMindlinSpringIsNotConservative) {
  Material a = soft, b = stiff;
  a.friction = b.friction = 100.0;
  for (const auto& [impact, loss] : {std::pair{0.6, 9.12e-2}, std::pair{0.3, 2.02e-2}}) {
    Collision k{a, b, 37.5e-6, 30e-6, 0.2, impact, 1.0 / 1000};
    k.friction = true;
    const Measured m1 = collide(k);
    k.dt_over_tc = 1.0 / 4000;
    const Measured m4 = collide(k);
    print("sticking, t_c/1000", m1);
    print("sticking, t_c/4000", m4);
    EXPECT_NEAR(m4.final_change, m1.final_change, 1e-3 * loss) << "impact parameter " << impact;
    EXPECT_NEAR(m4.final_change, -loss, 0.005 * loss) << "impact parameter " << impact;
  }
}

}  // namespace
}  // namespace cgcm::dem
