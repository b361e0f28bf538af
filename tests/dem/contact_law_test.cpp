// Unit checks of the pair-law parts against hand-evaluated formulas.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solver/dem/pair_law.hpp"
#include "solver/dem/time_step.hpp"

namespace cgcm::dem {
namespace {

TEST(ContactLaw, EffectiveConstantsErrata11) {
  const Material a{1e6, 0.42, 0.9, 0.5, 1500}, b{3e6, 0.3, 0.7, 0.2, 2500};
  const PairConstants c = pair_constants(a, b);
  EXPECT_DOUBLE_EQ(c.y_eff, 1.0 / ((1 - 0.42 * 0.42) / 1e6 + (1 - 0.09) / 3e6));
  EXPECT_DOUBLE_EQ(c.g_eff, 1.0 / (2 * (2 - 0.42) * 1.42 / 1e6 + 2 * 1.7 * 1.3 / 3e6));
  EXPECT_NEAR(c.beta, std::log(0.7) / std::sqrt(std::log(0.7) * std::log(0.7) + std::numbers::pi * std::numbers::pi), 1e-15);
  EXPECT_DOUBLE_EQ(c.friction, 0.2);
  EXPECT_EQ(damping_beta(1.0), 0.0);
}

TEST(ContactLaw, HertzNormalForceAndDampingSign) {
  const PairConstants c = pair_constants(Material{}, Material{});
  const double delta = 1e-6, r_eff = 18.75e-6, m_eff = 1.66e-10;
  const auto approaching = HertzNormal::force(c, delta, r_eff, m_eff, -0.1);
  const auto separating = HertzNormal::force(c, delta, r_eff, m_eff, +0.1);
  EXPECT_NEAR(approaching.elastic, 4.0 / 3.0 * c.y_eff * std::sqrt(r_eff) * std::pow(delta, 1.5), 1e-18);
  // dissipative: damping adds repulsion while approaching, removes it while separating
  EXPECT_GT(approaching.total, approaching.elastic);
  EXPECT_LT(separating.total, separating.elastic);
  const double damp = 2 * std::sqrt(5.0 / 6.0) * c.beta * std::sqrt(2 * c.y_eff * std::sqrt(r_eff * delta) * m_eff) * -0.1;
  EXPECT_NEAR(approaching.total - approaching.elastic, damp, 1e-12 * std::fabs(damp));
}

TEST(ContactLaw, MindlinStickSlipAndHistoryRotation) {
  const PairConstants c = pair_constants(Material{}, Material{});
  MindlinTangential t;
  const Vec3 n{0, 0, 1};
  const double srd = std::sqrt(18.75e-6 * 1e-6), q = std::sqrt(srd * 1.66e-10), fn = 1e-4, dt = 1e-7;
  // stick: small history, force = -S_t t + c_t v_t
  Vec3 h{1e-9, 0, 0};
  const Vec3 f = t.force(c, n, {0, 0, 0}, srd, q, fn, fn, dt, h);
  EXPECT_NEAR(f.x, -8 * c.g_eff * srd * 1e-9, 1e-20);
  // history out of the tangent plane is rotated into it, keeping its length
  Vec3 tilted{3e-9, 0, 4e-9};
  (void)t.force(c, n, {0, 0, 0}, srd, q, fn, fn, dt, tilted);
  EXPECT_NEAR(tilted.z, 0.0, 1e-24);
  EXPECT_NEAR(norm(tilted), 5e-9, 1e-20);
  // slip: large history, |f_t| capped at mu |f_n| and history rescaled to match
  Vec3 big{1e-5, 0, 0};  // S_t |t| = 3.9e-5 N against a cap of 0.5 * 1e-5 N
  const Vec3 fs = t.force(c, n, {0.01, 0, 0}, srd, q, 1e-5, 1e-5, dt, big);
  EXPECT_NEAR(norm(fs), 0.5 * 1e-5, 1e-18);
  EXPECT_LT(fs.x, 0.0);
  EXPECT_LT(norm(big), 1e-5);
}

TEST(ContactLaw, CohesionSaturationAndRange) {
  const PlainVdw plain{{1e-19, 1e-9}};
  const double r = 37.5e-6;
  EXPECT_DOUBLE_EQ(plain.force(-1e-7, r, r), physics::vdw_force(1e-19, 1e-9, r, r));
  EXPECT_DOUBLE_EQ(plain.force(0.5e-9, r, r), physics::vdw_force(1e-19, 1e-9, r, r));
  EXPECT_DOUBLE_EQ(plain.force(5e-9, r, r), physics::vdw_force(1e-19, 5e-9, r, r));
  const double theta = std::pow(1e6 / 7e10, 0.4);
  const ModifiedVdw mod{{1e-19, theta, 1e-9, 1.641e-7, 1.548e-7}};
  EXPECT_DOUBLE_EQ(mod.force(1e-7, r, r), physics::vdw_force(theta * 1e-19, 1e-9, r, r));
  EXPECT_DOUBLE_EQ(mod.force(3e-7, r, r), physics::vdw_force(1e-19, 3e-7 - 1.548e-7, r, r));
  // eq. (2.11): continuous at s_min^S to the precision of the Table 1 values
  EXPECT_NEAR(mod.force(1.641e-7 * (1 + 1e-9), r, r) / mod.force(1.641e-7, r, r), 1.0, 0.02);
}

TEST(ContactLaw, EmptyPartsCostNothing) {
  using Bare = PairLaw<HertzNormal, NoTangential, NoCohesion>;
  using Full = PairLaw<HertzNormal, MindlinTangential, ModifiedVdw>;
  static_assert(!Bare::has_history && !Bare::cohesive && Bare::range_factor == 1.0);
  static_assert(Full::has_history && Full::cohesive && Full::range_factor == 1.25);
  EXPECT_LE(sizeof(Bare), 1u);
}

TEST(TimeStep, HertzAndRayleighByHand) {
  const Material m{};
  const MaterialTable t({m});
  const double r = 37.5e-6, v = 0.5;
  const double mass = 1500 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double y_eff = 1e6 / (2 * (1 - 0.42 * 0.42));
  const double tc = 2.8683 * std::pow(mass * mass / 4 / (r / 2 * y_eff * y_eff * v), 0.2);
  const double g = 1e6 / (2 * 1.42);
  const double tr = std::numbers::pi * r * std::sqrt(1500 / g) / (0.1631 * 0.42 + 0.8766);
  const TimeStepLimit lim = time_step_limit(t, r, v, 0.5);
  EXPECT_NEAR(lim.hertz_time, tc, 1e-12 * tc);
  EXPECT_NEAR(lim.rayleigh_time, tr, 1e-12 * tr);
  EXPECT_DOUBLE_EQ(lim.limit, std::min(0.1 * tc, 0.2 * tr));
  EXPECT_DOUBLE_EQ(lim.recommended, 0.5 * lim.limit);
}

}  // namespace
}  // namespace cgcm::dem
