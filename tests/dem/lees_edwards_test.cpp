// Lees-Edwards (sliding periodic) boundary: the sheared ghost images against brute force,
// a contact across the sliding face against the same contact inside the box, momentum in
// the peculiar frame, bit-exact restart with shear, and the energy balance of an elastic
// sheared gas (viscous heating).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>

#include "solver/dem/shear.hpp"
#include "solver/dem/system.hpp"
#include "tests/dem/scenes.hpp"

namespace cgcm::dem {
namespace {

constexpr double d = 75e-6, rho = 1500.0;
const ModifiedVdw::Params kModified{4e-18, std::pow(1e6 / 7e10, 0.4), 1e-9, 1.641e-7, 1.548e-7};

// Separation x_a - x_b of the nearest image of b in a sliding box (offset delta): the layer
// s of boxes above (+1) or below (-1) is shifted by s delta in x, then x and y are periodic.
// Returns the separation and the layer, from which the image velocity is v_b + s gamma_dot L_z.
std::pair<Vec3, int> sheared_image(const Vec3& a, const Vec3& b, const PeriodicBox& box, double delta) {
  Vec3 best{};
  int best_layer = 0;
  double best_d2 = HUGE_VAL;
  for (int s = -1; s <= 1; ++s) {
    Vec3 r = a - b - Vec3{s * delta, 0.0, s * box.length.z};
    for (int k = 0; k < 2; ++k) r[k] -= box.length[k] * std::nearbyint(r[k] / box.length[k]);
    if (norm2(r) < best_d2) {
      best_d2 = norm2(r);
      best = r;
      best_layer = s;
    }
  }
  return {best, best_layer};
}

SystemConfig sheared_config(const PeriodicBox& box, double rate, CohesionModel coh) {
  SystemConfig c;
  c.box = box;
  c.box.shear_rate = rate;
  c.materials = {Material{}, Material{2e6, 0.3, 0.8, 0.3, 2500}};
  c.effects = {false, false, coh};
  c.modified_vdw = kModified;
  c.max_impact_speed = 0.5;
  return c;
}

TEST(LeesEdwards, ForcesMatchBruteForceAcrossTheSlidingFace) {
  // polydisperse, two materials, modified cohesion (range 1.25 (r_i + r_j)), frictionless:
  // the force of every pair depends only on the current separation and relative velocity,
  // so the neighbour-list/ghost forces can be compared with an O(N^2) sum over the nearest
  // sheared images. The offset puts many z images across the x face as well.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PeriodicBox box;
  box.length = {12 * d, 9 * d, 10 * d};
  const double rate = 800.0, delta = 0.37 * box.length.x;
  Particles p;
  for (std::uint32_t k = 0; k < 500; ++k) {
    const Vec3 x{u(rng) * box.length.x, u(rng) * box.length.y, u(rng) * box.length.z};
    const Vec3 c{0.05 * (u(rng) - 0.5), 0.05 * (u(rng) - 0.5), 0.05 * (u(rng) - 0.5)};
    p.add(x, c, (0.3 + 0.2 * u(rng)) * d, rho, k % 2, 1000 + 7 * k);
  }
  SystemConfig cfg = sheared_config(box, rate, CohesionModel::modified);
  add_streaming_profile(p, cfg.box, false);
  p.shear.offset = delta;
  System s(cfg, std::move(p));
  const Particles& q = s.particles();
  ASSERT_EQ(q.shear.offset, delta);
  const double vel = rate * box.length.z;
  ModifiedVdw vdw;
  vdw.params = kModified;
  std::vector<Vec3> want(q.n_owned);
  std::size_t across = 0, contacts = 0;
  for (std::size_t i = 0; i < q.n_owned; ++i)
    for (std::size_t j = i + 1; j < q.n_owned; ++j) {
      const auto [r, layer] = sheared_image(q.x[i], q.x[j], box, delta);
      const double sum = q.radius[i] + q.radius[j], dist = norm(r);
      if (dist >= 1.25 * sum) continue;
      const Vec3 n = (1.0 / dist) * r;
      const double overlap = sum - dist;
      Vec3 f = -vdw.force(-overlap, q.radius[i], q.radius[j]) * n;
      if (overlap > 0.0) {
        const Vec3 vij = q.v[i] - (q.v[j] + Vec3{layer * vel, 0.0, 0.0});
        const double m_eff = 1.0 / (q.inv_mass[i] + q.inv_mass[j]);
        f += HertzNormal::force(s.materials()(q.material[i], q.material[j]), overlap,
                                q.radius[i] * q.radius[j] / sum, m_eff, dot(vij, n)).total * n;
        ++contacts;
      }
      across += layer != 0 ? 1u : 0u;
      want[i] += f;
      want[j] -= f;
    }
  EXPECT_GT(across, 10u);
  EXPECT_GT(contacts, 20u);
  double f_scale = 0.0;
  for (const Vec3& f : want) f_scale = std::max(f_scale, norm(f));
  double worst = 0.0;
  for (std::size_t i = 0; i < q.n_owned; ++i) {
    EXPECT_LE(norm(q.force[i] - want[i]), 1e-9 * f_scale) << "particle id " << q.id[i];
    worst = std::max(worst, norm(q.force[i] - want[i]) / f_scale);
  }
}

TEST(LeesEdwards, NeighbourListHoldsEveryShearedPairOnce) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PeriodicBox box;
  box.length = {10 * d, 8 * d, 11 * d};
  Particles p;
  for (std::uint32_t k = 0; k < 400; ++k)
    p.add({u(rng) * box.length.x, u(rng) * box.length.y, u(rng) * box.length.z}, {}, 0.4 * d, rho, 0, k);
  p.shear.offset = 0.81 * box.length.x;
  System s(sheared_config(box, 500.0, CohesionModel::plain), std::move(p));
  const Particles& q = s.particles();
  std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
  for (std::size_t i = 0; i < q.n_owned; ++i)
    for (std::uint32_t k = s.neighbours().first()[i]; k < s.neighbours().first()[i + 1]; ++k) {
      const std::uint32_t a = q.id[i], b = q.id[s.neighbours().partner()[k]];
      ASSERT_TRUE(listed.insert({std::min(a, b), std::max(a, b)}).second) << "pair " << a << "-" << b << " twice";
    }
  std::size_t needed = 0;
  for (std::size_t i = 0; i < q.n_owned; ++i)
    for (std::size_t j = i + 1; j < q.n_owned; ++j)
      if (norm(sheared_image(q.x[i], q.x[j], box, q.shear.offset).first) < 1.25 * 0.8 * d) {
        ++needed;
        EXPECT_TRUE(listed.count({std::min(q.id[i], q.id[j]), std::max(q.id[i], q.id[j])}));
      }
  EXPECT_GT(needed, 30u);
}

// A cohesive pair held in contact, spinning and sliding, stacked along z. `sheared`: the
// lower particle (id 5) sits at the top of a sliding box and meets the image of id 9 from
// the layer above (x + delta, u_x + gamma_dot L_z); the pair drifts up through the top
// face, so both particles wrap (x by -delta, u_x by -gamma_dot L_z) during the contact,
// and delta wraps through L_x. Otherwise: the same pair in the middle of a plain box.
struct PairState {
  Vec3 v_rel, f5, w5, w9, hist;
  std::uint64_t rebuilds = 0;
  int wraps = 0;
};

PairState stacked_pair(bool sheared, std::size_t steps) {
  const double r = 0.5 * d, L = 8 * d, rate = 2500.0, vel = rate * L;
  SystemConfig c;
  c.box.length = {L, L, L};
  c.box.shear_rate = sheared ? rate : 0.0;
  c.effects = {true, true, CohesionModel::modified};
  c.modified_vdw = kModified;
  c.max_impact_speed = 0.5;
  const Vec3 drift{0.3, 0.0, 0.4};
  Particles p;
  const double z5 = sheared ? L - r + 1e-8 : 4 * d - r + 1e-8;
  const double z9 = sheared ? r - 1e-8 : 4 * d + r - 1e-8;
  const double x5 = 2 * d, delta = 7.5 * d;
  const double x9 = sheared ? x5 - delta + L : x5;           // its image above is at x5
  const Vec3 v9_shift{sheared ? -vel : 0.0, 0.0, 0.0};     // ... and moves at v9 + vel
  p.add({x5, 4 * d, z5}, drift + Vec3{0, 0.002, 0}, r, rho, 0, 5, {30, 0, 0});
  p.add({x9, 4 * d, z9}, drift + Vec3{0, -0.002, 0} + v9_shift, r, rho, 0, 9, {0, 0, -20});
  if (sheared) p.shear.offset = delta;
  System s(c, std::move(p));
  PairState out;
  double last_z5 = z5;
  for (std::size_t k = 0; k < steps; ++k) {
    s.step();
    const Particles& q = s.particles();
    const std::size_t a = q.id[0] == 5 ? 0 : 1;
    if (q.x[a].z < last_z5 - 0.5 * L) ++out.wraps;
    last_z5 = q.x[a].z;
  }
  const Particles& q = s.particles();
  const std::size_t a = q.id[0] == 5 ? 0 : 1, b = 1 - a;
  // relative velocity with the image of 9 nearest to 5
  const double dz = q.x[a].z - q.x[b].z;
  const double layer = std::fabs(dz) < 0.5 * L ? 0.0 : (dz > 0 ? 1.0 : -1.0);
  out.v_rel = q.v[a] - q.v[b] - Vec3{layer * q.shear.velocity, 0.0, 0.0};
  out.f5 = q.force[a];
  out.w5 = q.omega[a];
  out.w9 = q.omega[b];
  out.hist = s.history().find(q, s.neighbours(), 5, 9);
  out.rebuilds = s.rebuilds();
  return out;
}

TEST(LeesEdwards, ContactAcrossTheSlidingFaceEqualsTheSameContactInside) {
  const std::size_t steps = 400;
  const PairState inside = stacked_pair(false, steps);
  const PairState across = stacked_pair(true, steps);
  EXPECT_GE(across.wraps, 1) << "the pair should cross the sliding face";
  EXPECT_GT(across.rebuilds, 3u);
  ASSERT_GT(norm(inside.hist), 0.0) << "the pair should be in a loaded sticking contact";
  const auto close = [](const Vec3& a, const Vec3& b) { return norm(a - b) <= 1e-7 * (norm(a) + 1e-30); };
  EXPECT_TRUE(close(across.hist, inside.hist)) << norm(across.hist - inside.hist) / norm(inside.hist);
  EXPECT_TRUE(close(across.f5, inside.f5)) << norm(across.f5 - inside.f5) / norm(inside.f5);
  EXPECT_TRUE(close(across.v_rel, inside.v_rel)) << norm(across.v_rel - inside.v_rel) / norm(inside.v_rel);
  EXPECT_TRUE(close(across.w5, inside.w5));
  EXPECT_TRUE(close(across.w9, inside.w9));
}

// A sheared frictional, rotating, cohesive gas (the streaming profile added to a gas with
// zero mean velocity).
System sheared_gas(double rate, std::uint64_t seed, CohesionModel coh = CohesionModel::modified) {
  PeriodicBox box;
  Particles p = testing::granular_gas(10, d, 0.3, rho, 0.3, seed, box);
  box.shear_rate = rate;
  SystemConfig c;
  c.box = box;
  c.effects = {true, true, coh};
  c.modified_vdw = kModified;
  c.max_impact_speed = 1.0;
  add_streaming_profile(p, box, true);
  return System(c, std::move(p));
}

Vec3 peculiar_momentum(const System& s) {
  Vec3 m{};
  for (std::size_t i = 0; i < s.particles().n_owned; ++i)
    m += s.particles().mass[i] * peculiar_velocity(s.particles(), s.box(), i);
  return m;
}

TEST(LeesEdwards, PeculiarMomentumConservedToRoundOff) {
  // pair forces cancel and a wrap changes z and u_x together (c unchanged); sum m c_x
  // changes as -gamma_dot sum m v_z, which is zero here: every component is conserved
  const double rate = 4000.0;  // gamma_dot L_z = 3.3 m/s
  System s = sheared_gas(rate, 11);
  const Vec3 p0 = peculiar_momentum(s);
  s.run(600);
  const Vec3 p1 = peculiar_momentum(s);
  const double scale = s.particles().mass[0] * 0.3 * static_cast<double>(s.particles().n_owned);
  EXPECT_GT(s.rebuilds(), 2u);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(p1[k], p0[k], 1e-13 * scale) << "component " << k;
}

TEST(LeesEdwards, RestartIsBitExactWithShear) {
  const double rate = 4000.0;
  System a = sheared_gas(rate, 3);
  a.run(350);
  System b = System::restore(a.config(), a.save_state());
  a.run(250);
  b.run(250);
  const Particles &pa = a.particles(), &pb = b.particles();
  EXPECT_GT(a.rebuilds(), 3u);
  ASSERT_EQ(pa.size(), pb.size());
  EXPECT_EQ(pa.shear.offset, pb.shear.offset);
  EXPECT_GT(pa.shear.offset, 0.0);
  for (std::size_t i = 0; i < pa.size(); ++i) {
    ASSERT_EQ(pa.id[i], pb.id[i]);
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(pa.x[i][k], pb.x[i][k]) << "entry " << i;
      ASSERT_EQ(pa.v[i][k], pb.v[i][k]) << "entry " << i;
      ASSERT_EQ(pa.omega[i][k], pb.omega[i][k]) << "entry " << i;
    }
  }
  // another shear rate is another run
  SystemConfig other = a.config();
  other.box.shear_rate = 2.0 * rate;
  EXPECT_THROW((void)System::restore(other, a.save_state()), std::invalid_argument);
}

TEST(LeesEdwards, LayerProfileTellsTheImposedFlowFromABand) {
  PeriodicBox box;
  Particles p = testing::granular_gas(8, d, 0.2, rho, 0.0, 2, box);
  box.shear_rate = 1000.0;
  add_streaming_profile(p, box, false);  // exactly the imposed flow
  const LayerProfile flowing = layer_profile(p, box, 4);
  for (const Vec3& c : flowing.mean_c) EXPECT_LT(norm(c), 1e-15);
  EXPECT_LT(flowing.temperature_local, 1e-30);
  // a plug at rest: each layer lags the imposed profile by u_s at its mean height
  for (std::size_t i = 0; i < p.n_owned; ++i) p.v[i] = {};
  const LayerProfile plug = layer_profile(p, box, 4);
  for (std::size_t k = 0; k < 4; ++k) {
    double z = 0.0, n = 0.0;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (static_cast<std::size_t>(p.x[i].z / box.length.z * 4.0) == k) z += p.x[i].z, n += 1.0;
    EXPECT_NEAR(plug.mean_c[k].x, -box.streaming_velocity(z / n).x, 1e-12);
  }
  EXPECT_LT(plug.temperature_local, 0.2 * peculiar_temperature(p, box));  // within a layer the lag is small
}

// Elastic (e = 1), frictionless gas: no dissipation, so the peculiar energy grows by the
// work of the sliding boundary, dE/dt = -gamma_dot V sigma_xz = gamma_dot V tau (viscous
// heating), E = sum m c^2 / 2 + Hertz elastic energy of the contacts.
double peculiar_energy(const System& s, std::span<const PairForce> pairs) {
  const Particles& p = s.particles();
  double e = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) e += 0.5 * p.mass[i] * norm2(peculiar_velocity(p, s.box(), i));
  for (const PairForce& q : pairs) {
    if (!q.in_contact) continue;
    const double sum = p.radius[q.i] + p.radius[q.j];
    const double r_eff = p.radius[q.i] * p.radius[q.j] / sum;
    e += HertzNormal::elastic_energy(s.materials()(p.material[q.i], p.material[q.j]), sum - norm(q.r_ij), r_eff);
  }
  return e;
}

TEST(LeesEdwards, ElasticShearedGasHeatsAtTheViscousWorkRate) {
  PeriodicBox box;
  Particles p = testing::granular_gas(10, d, 0.1, rho, 0.1, 17, box);
  const double rate = 2000.0;  // gamma_dot d / sqrt(T) = 2.6 at the start
  box.shear_rate = rate;
  SystemConfig c;
  c.box = box;
  c.materials = {Material{1e6, 0.42, 1.0, 0.0, rho}};
  c.effects = {false, false, CohesionModel::none};
  c.max_impact_speed = 1.0;
  add_streaming_profile(p, box, false);
  System s(c, std::move(p));
  std::vector<PairForce> pairs;
  s.step_and_record(pairs);
  const double e0 = peculiar_energy(s, pairs), t0 = peculiar_temperature(s.particles(), s.box());
  double work = 0.0, tau_prev = stress_tensor(s.particles(), pairs, s.box()).shear_stress();
  const std::size_t steps = 3000;  // strain gamma_dot t = 4.5
  for (std::size_t k = 0; k < steps; ++k) {
    s.step_and_record(pairs);
    const double tau = stress_tensor(s.particles(), pairs, s.box()).shear_stress();
    work += 0.5 * (tau + tau_prev) * rate * box.volume() * s.dt();  // trapezoid
    tau_prev = tau;
  }
  const double e1 = peculiar_energy(s, pairs);
  EXPECT_GT(peculiar_temperature(s.particles(), s.box()), 1.5 * t0) << "viscous heating";
  EXPECT_GT(work, 0.0) << "the shear stress opposes the imposed shear";
  // the stress is sampled once per step (kinetic part at full-step velocities) and the
  // work summed by the trapezoid rule: measured 1.3e-5 of the work (T grows tenfold)
  EXPECT_NEAR(e1 - e0, work, 1e-3 * work);
}

}  // namespace
}  // namespace cgcm::dem
