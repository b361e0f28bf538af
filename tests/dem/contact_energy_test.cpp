// Total energy through one elastic binary contact, with the elastic energies the contact
// parts report (contact_energy(System), solver/dem/effects_law.hpp):
//     E = sum (m v^2/2 + I omega^2/2) + U_Hertz + U_Mindlin + U_vdW.
// e_p = 1 (beta = 0, so damp_n = damp_t = 0, material.hpp), no gravity, two materials
// and radii, approach off the axes with a drifting centre of mass and spinning
// particles. Errors are relative to the energy that passes through the contact,
// m* v_n^2/2 (v_n: normal approach speed), at the end of every step.
//  * frictionless, head-on and oblique (b = 0.6), dt = t_c/1500: |E - E0| <= 1e-6.
//  * frictional oblique (b = 0.6 and 0.3), sticking throughout: mu_p = 1e9, so the
//    Coulomb cap (which always binds in the last instants of a Hertz-Mindlin contact,
//    where mu_p f_n ~ delta^{3/2} falls faster than S_t |t| ~ delta^{1/2}; with mu_p = 100
//    it dissipates 0.4 % of m* v_n^2/2 at b = 0.6) is never reached (asserted). The
//    Mindlin spring U_t = (1/2) S_t |t|^2, S_t = 8 G* sqrt(r* delta), is not a potential:
//    S_t changes with the overlap while t is integrated from v_t, so E changes by the
//    stiffness work W_S = int (1/2) |t|^2 dS_t (summed here per step, trapezoidal in
//    |t|^2), reported separately: E - W_S is conserved to 1e-6 at every step, and W_S
//    after the impact is the loss energy_conservation_test pins (9.12 % of m* v_n^2/2 at
//    b = 0.6, 2.02 % at b = 0.3). That balance is only first order in dt (measured
//    2.4e-5, 1.2e-5, 5.4e-6, 2.5e-6 at b = 0.6 and t_c/2000 ... t_c/16000, the same
//    without spin), hence dt = t_c/50000: the history increment v_t dt and the turn of t
//    into the new tangent plane use the end-of-step normal, while velocity Verlet's work
//    on the particles is the average of the forces at both ends of the step.
//  * cohesive (plain eq. 2.8 and modified eq. 2.10), frictionless, the approach starting
//    inside the cohesion range: E including the vdW potential conserved to 1e-6.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>
#include <vector>

#include "solver/dem/effects_law.hpp"
#include "solver/dem/observables.hpp"
#include "solver/dem/system.hpp"
#include "solver/dem/time_step.hpp"

namespace cgcm::dem {
namespace {

struct Case {
  double impact_parameter = 0.0;  // offset of the approach lines / (r_a + r_b)
  double dt_over_tc = 1.0 / 1500;
  bool friction = false;
  CohesionModel cohesion = CohesionModel::none;
  double start_gap = 0.01;  // initial gap / (r_a + r_b)
  double v_rel = 0.2;       // [m/s]
  double mu = 1e9;          // mu_p with friction: the Coulomb cap out of reach
};

struct Measured {
  double max_error = 0.0;     // max |E - W_S - E0| / (m* v_n^2/2) over the steps
  double stiffness_work = 0;  // W_S / (m* v_n^2/2) after the impact
  double max_cap_use = 0.0;   // max |f_t| / (mu_p f_n)
  double max_cohesion = 0.0;  // max |U_vdW| / (m* v_n^2/2)
  std::size_t contact_steps = 0;
};

constexpr double r_a = 37.5e-6, r_b = 30e-6;

// Modified vdW with A^R = 4e-18 J and s_o solving eq. (2.11) exactly for these radii,
// F_vdw(A^R, s_min^S - s_o) = F_vdw(A^S, s_min^R): the Table 1 values satisfy it to ~1 %,
// and a force step of 1 % at s_min^S would cost Verlet an O(dt) energy error.
ModifiedVdw::Params continuous_modified_vdw() {
  ModifiedVdw::Params m{4e-18, std::pow(1e6 / 7e10, 0.4), 1e-9, 1.641e-7, 0.0};
  const double f_sat = physics::vdw_force(m.theta * m.hamaker_real, m.s_min_real, r_a, r_b);
  double lo = 1e-10, hi = 1e-7;  // F_vdw decreases with the gap
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (physics::vdw_force(m.hamaker_real, mid, r_a, r_b) > f_sat ? lo : hi) = mid;
  }
  m.s_o = m.s_min_soft - 0.5 * (lo + hi);
  return m;
}

SystemConfig config(const Case& k, double tc) {
  const double mu = k.friction ? k.mu : 0.0;
  SystemConfig c;
  c.box.length = {20 * 2 * r_a, 20 * 2 * r_a, 20 * 2 * r_a};
  c.materials = {Material{1e6, 0.42, 1.0, mu, 1500}, Material{5e6, 0.3, 1.0, mu, 2500}};
  c.effects = {k.friction, true, k.cohesion};
  c.modified_vdw = continuous_modified_vdw();
  c.plain_vdw = {1e-19, 1e-9};
  c.dt = k.dt_over_tc * tc;
  c.allow_dt_above_limit = true;
  return c;
}

// Tangential part of the recorded pair force over mu_p times its normal part.
double cap_use(const std::vector<PairForce>& pairs, double mu) {
  double worst = 0.0;
  for (const PairForce& q : pairs) {
    if (!q.in_contact) continue;
    const Vec3 n = (1.0 / norm(q.r_ij)) * q.r_ij;
    const double fn = dot(q.f_ij, n);
    worst = std::max(worst, norm(q.f_ij - fn * n) / (mu * fn));
  }
  return worst;
}

Measured collide(const Case& k) {
  const double sum = r_a + r_b;
  const double m_a = 1500 * 4.0 / 3.0 * std::numbers::pi * r_a * r_a * r_a;
  const double m_b = 2500 * 4.0 / 3.0 * std::numbers::pi * r_b * r_b * r_b;
  const double m_eff = m_a * m_b / (m_a + m_b), r_eff = r_a * r_b / sum;
  const double v_n = k.v_rel * std::sqrt(1.0 - k.impact_parameter * k.impact_parameter);
  const PairConstants pc = pair_constants(Material{1e6, 0.42, 1.0, 0, 1500}, Material{5e6, 0.3, 1.0, 0, 2500});
  const double tc = hertz_contact_time(pc.y_eff, r_eff, m_eff, v_n);
  const Vec3 u = (1.0 / std::sqrt(1.0 + 0.09 + 0.04)) * Vec3{1.0, 0.3, -0.2};
  const Vec3 w = (1.0 / norm(cross(u, Vec3{0, 0, 1}))) * cross(u, Vec3{0, 0, 1});
  const double along = std::sqrt(sum * sum - std::pow(k.impact_parameter * sum, 2)) + k.start_gap * sum;
  const Vec3 centre{20 * r_a, 20 * r_a, 20 * r_a}, v_cm{0.03, -0.02, 0.01};
  Particles p;
  p.add(centre - (0.5 * along) * u, v_cm + (m_b / (m_a + m_b) * k.v_rel) * u, r_a, 1500, 0, 7, {300, -200, 100});
  p.add(centre + (0.5 * along) * u + (k.impact_parameter * sum) * w, v_cm - (m_a / (m_a + m_b) * k.v_rel) * u, r_b,
        2500, 1, 11, {-150, 50, 400});
  System s(config(k, tc), std::move(p));

  // stiffness work: (1/2) dS_t times the mean |t|^2 of the step (at separation the
  // cleared history is replaced by the last one: the spring empties as S_t -> 0)
  const auto spring = [&](double& stiffness, double& t2) {
    const Particles& q = s.particles();
    const double delta = sum - norm(s.box().minimum_image(q.x[0], q.x[1]));
    stiffness = delta > 0.0 ? 8.0 * s.materials()(0, 1).g_eff * std::sqrt(r_eff * delta) : 0.0;
    t2 = k.friction ? norm2(s.history().find(q, s.neighbours(), 7, 11)) : 0.0;
  };
  const double scale = 0.5 * m_eff * v_n * v_n;
  const double e0 = kinetic_energy(s.particles(), true) + contact_energy(s).total();
  double stiffness = 0.0, t2 = 0.0, work = 0.0;
  spring(stiffness, t2);
  Measured out;
  std::vector<PairForce> pairs;
  bool touched = false;
  for (std::size_t step = 0; step < 200000; ++step) {
    s.step_and_record(pairs);
    double st = 0.0, tt = 0.0;
    spring(st, tt);
    work += 0.5 * (st - stiffness) * 0.5 * (t2 + (st > 0.0 ? tt : t2));
    stiffness = st;
    t2 = tt;
    const ContactEnergy el = contact_energy(s);
    const double e = kinetic_energy(s.particles(), true) + el.total();
    out.max_error = std::max(out.max_error, std::fabs(e - work - e0) / scale);
    out.max_cohesion = std::max(out.max_cohesion, std::fabs(el.cohesion) / scale);
    if (k.friction) out.max_cap_use = std::max(out.max_cap_use, cap_use(pairs, k.mu));
    if (st > 0.0) {
      touched = true;
      ++out.contact_steps;
    } else if (touched && (k.cohesion == CohesionModel::none || step > 3 * out.contact_steps)) {
      break;
    }
  }
  EXPECT_TRUE(touched);
  out.stiffness_work = work / scale;
  std::printf("[ energy  ] b = %.1f friction %d cohesion %d dt = t_c/%.0f: %zu contact steps, max |E - W_S - E0| %.3e,"
              " W_S %+.4e, cap use %.3f, max |U_vdW| %.3e (of m* v_n^2/2)\n",
              k.impact_parameter, k.friction, static_cast<int>(k.cohesion), 1.0 / k.dt_over_tc, out.contact_steps,
              out.max_error, out.stiffness_work, out.max_cap_use, out.max_cohesion);
  return out;
}

TEST(ContactEnergy, FrictionlessElasticContactConservesTotalEnergy) {
  for (double b : {0.0, 0.6}) {
    const Measured m = collide({b, 1.0 / 1500});
    EXPECT_LE(m.max_error, 1e-6) << "b = " << b;
    EXPECT_EQ(m.stiffness_work, 0.0);
  }
}

TEST(ContactEnergy, StickingFrictionalContactConservesEnergyLessTheStiffnessWork) {
  for (const auto& [b, loss] : {std::pair{0.6, 9.12e-2}, std::pair{0.3, 2.02e-2}}) {
    const Measured m = collide({b, 1.0 / 50000, true});
    EXPECT_LE(m.max_error, 1e-6) << "b = " << b;
    EXPECT_LT(m.max_cap_use, 1e-3) << "b = " << b;  // sticking throughout: no Coulomb dissipation
    EXPECT_NEAR(m.stiffness_work, -loss, 0.01 * loss) << "b = " << b;
    // first order in dt (see the header): halving dt halves the error
    const double coarse = collide({b, 1.0 / 4000, true}).max_error, fine = collide({b, 1.0 / 8000, true}).max_error;
    EXPECT_NEAR(coarse / fine, 2.0, 0.5) << "b = " << b;
  }
}

// Starts at a gap of 1 % (inside s_max = 25 %), at 0.05 m/s so that the vdW potential is
// a large part of the balance (max |U_vdW| = 0.94 (plain) and 0.58 (modified) of
// m* v_n^2/2). The error is second order in dt but the force varies on the scale of
// s_min = 1 nm (plain) or s_min^S - s_o = 9 nm (modified), not delta: measured 8.3e-5,
// 2.5e-5, 8.1e-6, 2.0e-6, 7.6e-7 (plain) and 7.5e-6, 1.8e-6, 4.4e-7, 1.1e-7, 2.9e-8
// (modified) at t_c/1500, 3000, 6000, 12000, 24000.
TEST(ContactEnergy, CohesiveElasticContactConservesTotalEnergy) {
  for (const auto& [coh, steps] : {std::pair{CohesionModel::plain, 30000.0}, std::pair{CohesionModel::modified, 6000.0}}) {
    const Measured m = collide({0.6, 1.0 / steps, false, coh, 0.01, 0.05});
    EXPECT_LE(m.max_error, 1e-6) << static_cast<int>(coh);
    EXPECT_GT(m.max_cohesion, 0.5) << static_cast<int>(coh);  // the potential is a visible part of the balance
  }
}

}  // namespace
}  // namespace cgcm::dem
