// The contact-part contract of solver/dem/contact.hpp:
//  * every part's elastic force is the derivative of its elastic_energy (central finite
//    differences at several overlaps and gaps, every branch of the cohesion models):
//    f . n = dU/d(delta) for the normal and cohesion parts, f_t = -dU/dt for Mindlin;
//  * a normal part written here, outside solver/dem, runs in the unmodified force kernel
//    through PairLaw<TestLinearNormal, NoTangential, NoCohesion>;
//  * the neighbour range factor is the law type's, and System takes it from there.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solver/dem/contact.hpp"
#include "solver/dem/effects_law.hpp"
#include "solver/dem/force_kernel.hpp"
#include "solver/dem/pair_law.hpp"

namespace cgcm::dem {
namespace {

constexpr double r_a = 37.5e-6, r_b = 30e-6, sum = r_a + r_b;
const Vec3 n_dir = (1.0 / std::sqrt(1.0 + 0.09 + 0.04)) * Vec3{1.0, 0.3, -0.2};

// Elastic materials (e = 1: no damping), Coulomb cap out of reach (mu = 100)
const PairConstants pc = pair_constants(Material{1e6, 0.42, 1.0, 100.0, 1500}, Material{5e6, 0.3, 1.0, 100.0, 2500});

// The Contact of the pair at overlap delta (< 0: gap), at rest, as the kernel builds it.
Contact at(double delta) {
  const double dist = sum - delta;
  Contact c = contact_geometry(dist * n_dir, dist, r_a, r_b);
  if (c.delta > 0.0) contact_kinematics<true, true>(c, pc, 1.0 / 3e-10, 1.0 / 2e-10, {}, {}, {}, {}, 0.0);
  return c;
}

// Central difference of U(delta) with step h = rel * scale.
template <class U>
double derivative(U&& u, double delta, double h) {
  return (u(delta + h) - u(delta - h)) / (2.0 * h);
}

TEST(ContactContract, HertzForceIsTheDerivativeOfItsEnergy) {
  const HertzNormal hertz;
  for (double frac : {1e-4, 1e-3, 1e-2, 5e-2}) {
    const double delta = frac * sum;
    const double du = derivative([&](double d) { return hertz.elastic_energy(at(d)); }, delta, 1e-4 * delta);
    const NormalResult f = hertz.force(at(delta));
    EXPECT_NEAR(du, f.elastic, 1e-7 * f.elastic) << "overlap " << frac;
    EXPECT_EQ(f.total, f.elastic);  // e = 1: no damping
  }
}

TEST(ContactContract, MindlinSpringForceIsMinusTheGradientOfItsEnergy) {
  const MindlinTangential mindlin;
  const Vec3 e1 = (1.0 / std::sqrt(0.09 + 1.0)) * Vec3{-0.3, 1.0, 0.0};  // in the tangent plane
  const Vec3 e2 = cross(n_dir, e1);
  for (double frac : {1e-3, 1e-2}) {
    const Contact c = at(frac * sum);
    const NormalResult fn = HertzNormal::force(c);
    for (double len : {1e-9, 1e-7}) {
      const Vec3 t = len * (0.6 * e1 + 0.8 * e2);
      Vec3 h = t;  // dt = 0, v_t = 0: the force is the spring's alone, the history unchanged
      const Vec3 f = mindlin.force(c, fn, h);
      ASSERT_LT(norm(f), c.pc->friction * fn.total);  // sticking
      const double step = 1e-4 * len;
      for (const Vec3& e : {e1, e2}) {
        const double du = (mindlin.elastic_energy(c, t + step * e) - mindlin.elastic_energy(c, t - step * e)) / (2 * step);
        EXPECT_NEAR(-du, dot(f, e), 1e-7 * norm(f)) << "overlap " << frac << ", |t| " << len;
      }
      EXPECT_NEAR(dot(f, n_dir), 0.0, 1e-12 * norm(f));
    }
  }
}

// f . n = -f_v = dU/d(delta) = -dU/ds at gaps s = -delta in every branch; U continuous at
// the branch points and zero at the range limit s_max = (r_a + r_b)/4.
template <class Cohesion>
void check_cohesion(const Cohesion& coh, const std::vector<double>& gaps, double shift, double s_sat) {
  const auto u = [&](double d) { return coh.elastic_energy(at(d)); };
  for (double s : gaps) {
    const double scale = s > s_sat ? s - shift : 1e-8;  // the distance that sets the curvature
    const double du = derivative(u, -s, 1e-4 * scale);
    const double f = coh.force(at(-s));
    EXPECT_NEAR(du, -f, 1e-7 * f) << "gap " << s;
    EXPECT_LT(u(-s), 0.0) << "gap " << s;
  }
  const double s_max = 0.25 * sum;
  EXPECT_EQ(u(-s_max * (1 + 1e-12)), 0.0);
  EXPECT_NEAR(u(-s_max * (1 - 1e-9)), 0.0, 1e-8 * std::fabs(u(-0.5 * s_max)));
  EXPECT_NEAR(u(-s_sat * (1 + 1e-12)), u(-s_sat), 1e-10 * std::fabs(u(-s_sat)));
}

TEST(ContactContract, PlainVdwForceIsTheDerivativeOfItsPotential) {
  const PlainVdw plain{{1e-19, 1e-9}};
  // saturated (overlap, below s_min), then eq. (2.9) from s_min to s_max = 16.9 um
  check_cohesion(plain, {-1e-7, 0.5e-9, 2e-9, 1e-7, 1e-6, 5e-6, 15e-6}, 0.0, 1e-9);
}

TEST(ContactContract, ModifiedVdwForceIsTheDerivativeOfItsPotential) {
  const ModifiedVdw mod{{4e-18, std::pow(1e6 / 7e10, 0.4), 1e-9, 1.641e-7, 1.548e-7}};
  // saturated (overlap, below s_min^S), then eq. (2.9) at s - s_o
  check_cohesion(mod, {-1e-6, 1e-8, 1.6e-7, 1.7e-7, 3e-7, 1e-6, 5e-6, 15e-6}, 1.548e-7, 1.641e-7);
}

// Hamaker's closed form against a quadrature of eq. (2.9) (independent of the FD above).
TEST(ContactContract, HamakerPotentialIntegratesEq29) {
  const double a = 1e-19, s0 = 2e-8, s1 = 4e-6;
  const int n = 20000;  // Simpson in log s
  const double l0 = std::log(s0), l1 = std::log(s1), h = (l1 - l0) / n;
  double w = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double s = std::exp(l0 + k * h);
    const double f = physics::vdw_force(a, s, r_a, r_b) * s;
    w += (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0)) * f;
  }
  w *= h / 3.0;
  EXPECT_NEAR(hamaker_potential(a, s1, r_a, r_b) - hamaker_potential(a, s0, r_a, r_b), w, 1e-10 * w);
}

// A normal part written outside solver/dem: a linear spring f = k delta, energy k delta^2/2.
struct TestLinearNormal {
  static constexpr double range_factor = 1.0;
  double stiffness = 250.0;  // [N/m]
  [[nodiscard]] NormalResult force(const Contact& c) const noexcept {
    const double f = stiffness * c.delta;
    return {f, f, 0.0, 0.0};
  }
  [[nodiscard]] double elastic_energy(const Contact& c) const noexcept { return 0.5 * stiffness * c.delta * c.delta; }
};
static_assert(NormalPart<TestLinearNormal>);

// Two particles overlapping by delta along n_dir, listed as one pair (0, 1).
struct Pair {
  Particles p;
  NeighbourList nl;
  ContactHistory history;
  MaterialTable materials{{Material{1e6, 0.42, 1.0, 0.5, 1500}}};
  explicit Pair(double delta) {
    p.add({1e-3, 1e-3, 1e-3}, {0.01, 0, 0}, r_a, 1500, 0, 1, {10, 20, 30});
    p.add(Vec3{1e-3, 1e-3, 1e-3} - (sum - delta) * n_dir, {}, r_b, 1500, 0, 2);
    nl.assign({0, 1, 1}, {1});
  }
};

TEST(ContactContract, APartFromOutsidePlugsIntoTheKernel) {
  using Law = PairLaw<TestLinearNormal, NoTangential, NoCohesion>;
  static_assert(Law::range_factor == 1.0 && !Law::has_history && !Law::cohesive);
  const double delta = 1e-3 * sum;
  Pair pair(delta);
  Law law;
  law.normal.stiffness = 400.0;
  accumulate_pair_forces<Law, true, false>(pair.p, pair.nl, pair.history, pair.materials, law, 1e-7, nullptr);
  const Vec3 want = (400.0 * delta) * n_dir;  // n from j = 1 to i = 0
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(pair.p.force[0][d], want[d], 1e-12 * norm(want)) << d;
    EXPECT_NEAR(pair.p.force[1][d], -want[d], 1e-12 * norm(want)) << d;
  }
  EXPECT_EQ(norm(pair.p.torque[0]) + norm(pair.p.torque[1]), 0.0);  // no tangential part, no torque
  // its energy goes through the same contract
  const ContactEnergy e = contact_energy(pair.p, pair.nl, pair.history, pair.materials, law);
  const double overlap = sum - norm(pair.p.x[0] - pair.p.x[1]);  // delta as the positions give it
  EXPECT_NEAR(e.normal, 0.5 * 400.0 * overlap * overlap, 1e-14 * e.normal);
  EXPECT_EQ(e.tangential + e.cohesion, 0.0);
}

// The torque of the tangential force is the kernel's: T_i = -a_i n x f_t, T_j = -a_j n x f_t.
TEST(ContactContract, KernelAppliesTheTangentialTorqueFromTheArms) {
  using Law = PairLaw<HertzNormal, MindlinTangential, NoCohesion>;
  const double delta = 1e-2 * sum;
  Pair pair(delta);
  pair.history.values.assign(1, Vec3{});
  pair.history.active.assign(1, 0);
  accumulate_pair_forces<Law, true, false>(pair.p, pair.nl, pair.history, pair.materials, Law{}, 1e-7, nullptr);
  const Vec3 f = pair.p.force[0];
  const Vec3 ft = f - dot(f, n_dir) * n_dir;
  ASSERT_GT(norm(ft), 0.0);
  const Vec3 nxft = cross(n_dir, ft);
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(pair.p.torque[0][d], -(r_a - 0.5 * delta) * nxft[d], 1e-9 * norm(nxft) * r_a) << d;
    EXPECT_NEAR(pair.p.torque[1][d], -(r_b - 0.5 * delta) * nxft[d], 1e-9 * norm(nxft) * r_a) << d;
  }
  EXPECT_EQ(pair.history.active[0], 1);
}

TEST(ContactContract, RangeFactorComesFromTheLawType) {
  static_assert(PairLaw<HertzNormal, MindlinTangential, PlainVdw>::range_factor == PlainVdw::range_factor);
  static_assert(PairLaw<HertzNormal, NoTangential, NoCohesion>::range_factor == 1.0);
  static_assert(sizeof(PairLaw<HertzNormal, NoTangential, NoCohesion>) <= 1);  // empty parts take no room
  EXPECT_EQ(range_factor(Effects{true, true, CohesionModel::none}), 1.0);
  EXPECT_EQ(range_factor(Effects{false, false, CohesionModel::plain}), 1.25);
  EXPECT_EQ(range_factor(Effects{true, false, CohesionModel::modified}), 1.25);
}

}  // namespace
}  // namespace cgcm::dem
