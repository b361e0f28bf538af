// Lees-Edwards shear (simple shear u_x = gamma_dot (z - L_z/2), sliding periodic z faces) over
// the domain decomposition (issue 15), each body at 1, 2 and 3 ranks
// (tests/parallel/CMakeLists.txt). Every rank also runs the same scene serially, and the
// decomposed state, gathered by id, is compared with it: the processor grid (x uncut), a
// sheared frictional gas through migrations across rank faces and the sliding faces, a pair
// in contact across the sliding face and a rank face, and the snapshots and checkpoints of a
// sheared run (the serial Lees-Edwards records; restart N -> M).
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

#include "solver/dem/granular_gas.hpp"
#include "solver/dem/observables.hpp"
#include "solver/dem/shear.hpp"
#include "solver/dem/system.hpp"
#include "solver/io/checkpoint.hpp"
#include "solver/io/snapshot.hpp"
#include "solver/parallel/decomposition.hpp"
#include "solver/parallel/mpi_halo.hpp"
#include "solver/parallel/parallel_io.hpp"
#include "tests/parallel/mpi_test_util.hpp"

namespace cgcm::parallel {
namespace {

namespace fs = std::filesystem;
using test::allgather, test::broadcast, test::FirstRanks, test::max_over_ranks, test::SharedDir, test::world_rank, test::world_size;

double sum_over_world(double v) {
  double s = 0.0;
  MPI_Allreduce(&v, &s, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return s;
}

// ---- the scene: a sheared frictional, rotating gas

struct Scene {
  dem::SystemConfig config;
  dem::Particles particles;
};

// 11^3 = 1331 spheres of 100 um at phi = 0.3 (a cube of 13.3 d), frictional and rotating,
// e = 0.7, peculiar rms speed 1 m/s, sheared at gamma_dot = 2000 1/s (gamma_dot L_z = 2.65
// m/s), with a skin of 0.2 d (a rebuild about every 6 steps: the sheared bound grows with
// |gamma_dot| ghost_cut, system.cpp). The image offset starts just below L_x, so it passes L_x
// and is wrapped during the run.
Scene sheared_scene(bool cohesive = false) {
  Scene s;
  s.particles = dem::granular_gas(11, 1e-4, 0.3, 2500.0, 1.0, 5, s.config.box);
  s.config.box.shear_rate = 2000.0;
  s.config.materials[0].density = 2500.0;
  s.config.materials[0].restitution = 0.7;
  s.config.max_impact_speed = 6.0;
  s.config.skin_fraction = 0.2;
  for (std::size_t i = 0; i < s.particles.n_owned; ++i)  // some spin, so that rotation matters
    s.particles.omega[i] = {1e4 * std::sin(static_cast<double>(i)), 1e4 * std::cos(2.0 * static_cast<double>(i)), 0.0};
  dem::add_streaming_profile(s.particles, s.config.box, true);
  s.particles.shear.offset = 0.995 * s.config.box.length.x;
  if (cohesive) {
    s.config.effects.cohesion = dem::CohesionModel::plain;
    s.config.plain_vdw.hamaker = 1e-17;  // strong enough to bind slow pairs of 100 um spheres
  }
  return s;
}

struct Decomposed {
  std::shared_ptr<const Decomposition> dec;
  std::shared_ptr<MpiHalo> halo;
  std::unique_ptr<dem::System> system;
};

Decomposed decompose(const Scene& scene, std::array<int, 3> grid = {0, 0, 0}, MPI_Comm comm = MPI_COMM_WORLD) {
  Decomposed d;
  d.dec = std::make_shared<const Decomposition>(comm, scene.config.box.length, grid, std::array<int, 3>{0, 0, 0},
                                                nullptr, /*sheared=*/true);
  d.halo = std::make_shared<MpiHalo>(d.dec, scene.config.box);
  dem::Particles mine = scene.particles;
  keep_owned(mine, *d.dec, scene.config.box);
  d.system = std::make_unique<dem::System>(scene.config, std::move(mine), d.halo);
  return d;
}

// ---- comparing with the serial run

struct State {
  Vec3 x, v, omega;
  double mass = 0.0;
};

// Every rank's owned particles, by id, on every rank (test only: O(N) per rank).
std::map<std::uint32_t, State> gather(const dem::Particles* p) {
  std::vector<double> mine;
  if (p)
    for (std::size_t i = 0; i < p->n_owned; ++i)
      mine.insert(mine.end(), {static_cast<double>(p->id[i]), p->x[i].x, p->x[i].y, p->x[i].z, p->v[i].x, p->v[i].y,
                               p->v[i].z, p->omega[i].x, p->omega[i].y, p->omega[i].z, p->mass[i]});
  const std::vector<double> all = allgather(mine);
  std::map<std::uint32_t, State> out;
  for (std::size_t k = 0; k + 11 <= all.size(); k += 11) {
    const auto id = static_cast<std::uint32_t>(all[k]);
    EXPECT_TRUE(out.emplace(id, State{{all[k + 1], all[k + 2], all[k + 3]},
                                      {all[k + 4], all[k + 5], all[k + 6]},
                                      {all[k + 7], all[k + 8], all[k + 9]},
                                      all[k + 10]})
                    .second)
        << "particle id " << id << " is owned by two ranks";
  }
  return out;
}

// The active tangential histories (pair_key -> displacement from the smaller to the larger id)
// of every rank, on every rank.
std::map<std::uint64_t, Vec3> gather_history(const dem::System* s) {
  std::vector<double> mine;
  if (s) {
    const dem::Particles& p = s->particles();
    const auto& first = s->neighbours().first();
    const auto& partner = s->neighbours().partner();
    for (std::size_t i = 0; i < p.n_owned; ++i)
      for (std::uint32_t k = first[i]; k < first[i + 1]; ++k) {
        if (!s->history().active[k]) continue;
        const std::uint32_t a = p.id[i], b = p.id[partner[k]];
        const Vec3 h = a < b ? s->history().values[k] : -s->history().values[k];
        mine.insert(mine.end(), {static_cast<double>(std::min(a, b)), static_cast<double>(std::max(a, b)), h.x, h.y, h.z});
      }
  }
  const std::vector<double> all = allgather(mine);
  std::map<std::uint64_t, Vec3> out;
  for (std::size_t k = 0; k + 5 <= all.size(); k += 5)
    out[dem::pair_key(static_cast<std::uint32_t>(all[k]), static_cast<std::uint32_t>(all[k + 1]))] =
        Vec3{all[k + 2], all[k + 3], all[k + 4]};
  return out;
}

// The state b as the image nearest to a in a sliding box (offset delta, image speed u):
// the layers above and below are shifted by +-delta and stream at +-u along x.
State nearest_image(const State& a, State b, const dem::PeriodicBox& box, const dem::ShearImages& shear) {
  const double layers = std::nearbyint((a.x.z - b.x.z) / box.length.z);
  b.x += Vec3{layers * shear.offset, 0.0, layers * box.length.z};
  b.v.x += layers * shear.velocity;
  for (int d = 0; d < 2; ++d) b.x[d] += box.length[d] * std::nearbyint((a.x[d] - b.x[d]) / box.length[d]);
  return b;
}

// Largest |difference| of a decomposed state from the reference one, relative to the box
// (positions), to the reference's rms speed (velocities, lab frame) and rms spin.
struct Deviation {
  double x = 0, v = 0, omega = 0;
};

Deviation compare(const std::map<std::uint32_t, State>& got, const std::map<std::uint32_t, State>& ref,
                  const dem::PeriodicBox& box, const dem::ShearImages& shear) {
  double v2 = 0, w2 = 0;
  for (const auto& [id, s] : ref) v2 += norm2(s.v), w2 += norm2(s.omega);
  const auto n = static_cast<double>(ref.size());
  const double v_rms = std::sqrt(v2 / n), w_rms = std::sqrt(w2 / n);
  Deviation dev;
  EXPECT_EQ(got.size(), ref.size());
  for (const auto& [id, s] : ref) {
    const auto it = got.find(id);
    if (it == got.end()) {
      ADD_FAILURE() << "particle id " << id << " is missing from the decomposed run";
      continue;
    }
    const State g = nearest_image(s, it->second, box, shear);
    dev.x = std::max(dev.x, norm(g.x - s.x) / box.length.x);
    dev.v = std::max(dev.v, norm(g.v - s.v) / v_rms);
    dev.omega = std::max(dev.omega, norm(g.omega - s.omega) / w_rms);
  }
  return dev;
}

std::map<std::uint32_t, State> serial_state(const dem::System& s) {
  std::map<std::uint32_t, State> out;
  const dem::Particles& p = s.particles();
  for (std::size_t i = 0; i < p.n_owned; ++i) out[p.id[i]] = {p.x[i], p.v[i], p.omega[i], p.mass[i]};
  return out;
}

// ---- the processor grid

TEST(ShearedGrid, LeavesXUncut) {
  const Vec3 cube{1, 1, 1};
  EXPECT_EQ(choose_grid(8, cube), (std::array<int, 3>{2, 2, 2}));  // unsheared: x is cut
  EXPECT_EQ(choose_grid(8, cube, {0, 0, 0}, true), (std::array<int, 3>{1, 2, 4}));
  EXPECT_EQ(choose_grid(12, {4, 1, 1}, {0, 0, 0}, true), (std::array<int, 3>{1, 3, 4}));
  EXPECT_EQ(choose_grid(3, {1, 1, 1}, {0, 0, 0}, true), (std::array<int, 3>{1, 1, 3}));
  EXPECT_THROW((void)choose_grid(4, cube, {8, 1, 1}, true), std::invalid_argument);  // y and z hold 1 process
  const int n = world_size();
  const Scene s = sheared_scene();
  const Decomposed d = decompose(s);
  EXPECT_EQ(d.dec->grid()[0], 1);
  if (n > 1) {  // an explicit grid that cuts x is refused, naming the grid and the reason
    try {
      const Decomposition bad(MPI_COMM_WORLD, s.config.box.length, {n, 1, 1}, {0, 0, 0}, nullptr, true);
      ADD_FAILURE() << "no error";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(std::to_string(n) + " x 1 x 1 cuts x"), std::string::npos) << what;
      EXPECT_NE(what.find("Lees-Edwards"), std::string::npos) << what;
    }
    // a halo over a decomposition made without the flag refuses it as well
    const auto plain = std::make_shared<const Decomposition>(MPI_COMM_WORLD, s.config.box.length,
                                                             std::array<int, 3>{n, 1, 1});
    EXPECT_THROW(MpiHalo(plain, s.config.box), std::invalid_argument);
  }
}

// ---- the sheared gas against the serial run

// After 160 steps (several rebuilds; particles crossing rank faces and the sliding faces,
// the image offset wrapped through L_x): the decomposed run follows the serial one to
// round-off (the summation order differs: pairs across a rank face add their force to a
// ghost, folded later), with the same count, mass, x momentum and shear stress.
void expect_serial_agreement(bool cohesive, std::array<int, 3> grid) {
  const Scene s = sheared_scene(cohesive);
  Decomposed d = decompose(s, grid);
  dem::System serial(s.config, s.particles);
  const double offset0 = serial.particles().shear.offset;
  const double mass = dem::total_mass(serial.particles());
  // crossings of the sliding faces in the serial run (z jumps by about L_z at a wrap)
  std::vector<double> last_z(serial.particles().n_owned);
  for (std::size_t i = 0; i < serial.particles().n_owned; ++i) last_z[serial.particles().id[i]] = serial.particles().x[i].z;
  long crossed = 0;
  std::uint64_t migrated = 0;
  std::vector<dem::PairForce> pairs_ser, pairs_par;
  const int steps = 160;
  for (int k = 0; k < steps; ++k) {
    if (k + 1 < steps) {
      serial.step();
      d.system->step();
    } else {
      serial.step_and_record(pairs_ser);
      d.system->step_and_record(pairs_par);
    }
    migrated += d.halo->traffic().migrated;
    d.halo->reset_traffic();
    const dem::Particles& q = serial.particles();
    for (std::size_t i = 0; i < q.n_owned; ++i) {
      if (std::abs(q.x[i].z - last_z[q.id[i]]) > 0.5 * s.config.box.length.z) ++crossed;
      last_z[q.id[i]] = q.x[i].z;
    }
  }
  const dem::Particles& ps = serial.particles();
  const dem::Particles& pp = d.system->particles();
  EXPECT_EQ(d.system->steps(), serial.steps());
  EXPECT_EQ(d.system->rebuilds(), serial.rebuilds());
  EXPECT_GT(serial.rebuilds(), 3u);
  EXPECT_GT(crossed, 10) << "particles must cross the sliding faces";
  EXPECT_LT(ps.shear.offset, offset0) << "the offset must pass L_x and be wrapped";
  EXPECT_EQ(pp.shear.offset, ps.shear.offset);  // every process advances and wraps it as the serial run
  const double moved = sum_over_world(static_cast<double>(migrated));
  if (world_size() > 1) {
    EXPECT_GT(moved, 20.0) << "particles must change process";
  }

  // count and every particle's mass exactly (and their sum to the order of the sum), the x
  // momentum to round-off
  EXPECT_EQ(sum_over_world(static_cast<double>(pp.n_owned)), static_cast<double>(ps.n_owned));
  const auto par = gather(&pp), ser = serial_state(serial);
  std::size_t same_mass = 0;
  for (const auto& [id, st] : ser) {
    const auto it = par.find(id);
    same_mass += it != par.end() && it->second.mass == st.mass ? 1 : 0;
  }
  EXPECT_EQ(same_mass, ps.n_owned);
  const double mass_par = sum_over_world(dem::total_mass(pp));
  EXPECT_NEAR(mass_par, mass, 1e-13 * mass);  // 1331 terms added in another order
  double scale = 0.0;  // sum of m |v|: the size of the round-off
  for (std::size_t i = 0; i < ps.n_owned; ++i) scale += ps.mass[i] * norm(ps.v[i]);
  const double px_par = sum_over_world(dem::momentum(pp).x), px_ser = dem::momentum(ps).x;
  EXPECT_LT(std::abs(px_par - px_ser), 1e-13 * scale) << px_par << " vs " << px_ser;

  // measured at 1-4 ranks: x <= 4.4e-14, v <= 7.4e-13, omega <= 7.1e-13, history <= 4.4e-12,
  // p_x <= 9e-16 of sum m|v|, tau, p and T <= 1.7e-14
  const Deviation dev = compare(par, ser, s.config.box, ps.shear);
  EXPECT_LT(dev.x, 1e-12);
  EXPECT_LT(dev.v, 1e-10);
  EXPECT_LT(dev.omega, 1e-10);

  // the whole-box stress and temperature (eqs. 2.15, 2.16) of the last step's pairs
  const dem::StressTensor st = dem::stress_tensor(ps, pairs_ser, s.config.box);
  const double t_ser = dem::peculiar_temperature(ps, s.config.box);
  const io::ShearRecord r = shear_record(MPI_COMM_WORLD, *d.system, pairs_par);
  const double tau_dev = std::abs(r.shear_stress - st.shear_stress()) / std::abs(st.shear_stress());
  const double p_dev = std::abs(r.pressure - st.pressure()) / st.pressure();
  const double t_dev = std::abs(r.temperature - t_ser) / t_ser;
  EXPECT_GT(st.shear_stress(), 0.0) << "the gas resists the shear";
  EXPECT_LT(tau_dev, 1e-12);
  EXPECT_LT(p_dev, 1e-12);
  EXPECT_LT(t_dev, 1e-12);

  // every tangential history kept, to round-off
  const auto h_par = gather_history(d.system.get());
  const auto h_ser = gather_history(world_rank() == 0 ? &serial : nullptr);  // the serial run's, from rank 0
  EXPECT_EQ(h_par.size(), h_ser.size());
  EXPECT_GT(h_ser.size(), 50u);
  double worst = 0.0, largest = 0.0;
  for (const auto& [key, h] : h_ser) {
    largest = std::max(largest, norm(h));
    const auto it = h_par.find(key);
    if (it == h_par.end()) {
      ADD_FAILURE() << "history of pair " << (key >> 32) << "-" << (key & 0xffffffffu) << " lost";
      continue;
    }
    worst = std::max(worst, norm(it->second - h));
  }
  EXPECT_LT(worst, 1e-9 * largest);
  // contacts across a sliding face whose partner another rank owns
  long both = 0;
  {
    const auto& first = d.system->neighbours().first();
    const auto& partner = d.system->neighbours().partner();
    for (std::size_t i = 0; i < pp.n_owned; ++i)
      for (std::uint32_t k = first[i]; k < first[i + 1]; ++k) {
        const std::uint32_t j = partner[k];
        if (!d.system->history().active[k] || j < pp.n_owned) continue;
        const bool sliding = pp.x[j].z < 0.0 || pp.x[j].z >= s.config.box.length.z;
        if (sliding && !d.dec->owns(s.config.box.wrap(pp.x[j]))) ++both;
      }
  }
  const double straddling = sum_over_world(static_cast<double>(both));
  if (world_size() > 1 && d.dec->grid()[2] > 1) {
    EXPECT_GT(straddling, 0.0) << "no contact straddles the sliding face and a rank face";
  }
  if (world_rank() == 0)
    std::printf("[ ranks %d grid %dx%dx%d%s ] %lu rebuilds, %ld sliding-face crossings, %.0f migrations, %.0f "
                "contacts across the sliding and a rank face; deviation x %.2e v %.2e omega %.2e history %.2e; "
                "tau %.2e p %.2e T %.2e; p_x %.2e of sum m|v|\n",
                world_size(), d.dec->grid()[0], d.dec->grid()[1], d.dec->grid()[2], cohesive ? " cohesive" : "",
                static_cast<unsigned long>(serial.rebuilds()), crossed, moved, straddling, dev.x, dev.v, dev.omega,
                largest > 0 ? worst / largest : 0.0, tau_dev, p_dev, t_dev, std::abs(px_par - px_ser) / scale);
}

TEST(ShearedHalo, FrictionalGasAgreesWithTheSerialRun) { expect_serial_agreement(false, {0, 0, 0}); }
TEST(ShearedHalo, CohesiveGasAgreesWithTheSerialRun) { expect_serial_agreement(true, {0, 0, 0}); }
// every rank along y: z uncut, so the sliding images are each process's own, relayed along y
TEST(ShearedHalo, AgreesWithTheSerialRunWithYCut) { expect_serial_agreement(false, {1, world_size(), 1}); }

// ---- a pair in contact across the sliding face and a rank face

// A cohesive pair held in contact, spinning and sliding (tests/dem/lees_edwards_test.cpp's
// stacked pair): id 5 at the top of the box meets the image of id 9 from the layer above;
// the pair drifts up through the top face, so both wrap (x by -delta, u_x by -gamma_dot L_z)
// and, with z cut, move from the top process to the bottom one during the contact. The
// decomposed run keeps its tangential history and follows the serial run.
struct PairRun {
  Vec3 hist, f5, v5, v9, w5, w9;
  std::uint64_t rebuilds = 0;
};

Scene stacked_pair() {
  constexpr double d = 75e-6, rho = 1500.0;
  const double r = 0.5 * d, L = 8 * d, rate = 2500.0, vel = rate * L;
  Scene s;
  s.config.box.length = {L, L, L};
  s.config.box.shear_rate = rate;
  s.config.effects = {true, true, dem::CohesionModel::modified};
  s.config.modified_vdw = {4e-18, std::pow(1e6 / 7e10, 0.4), 1e-9, 1.641e-7, 1.548e-7};
  s.config.max_impact_speed = 0.5;
  const Vec3 drift{0.3, 0.0, 0.4};
  const double x5 = 2 * d, delta = 7.5 * d;
  s.particles.add({x5, 4 * d, L - r + 1e-8}, drift + Vec3{0, 0.002, 0}, r, rho, 0, 5, {30, 0, 0});
  // its image above is at x5 and moves at v9 + vel
  s.particles.add({x5 - delta + L, 4 * d, r - 1e-8}, drift + Vec3{-vel, -0.002, 0}, r, rho, 0, 9, {0, 0, -20});
  s.particles.shear.offset = delta;
  return s;
}

// The pair's state: of the serial System (reduce = false), or summed over the ranks that hold
// its particles and list the pair (each particle owned, and the pair listed, by one rank).
PairRun pair_state(const dem::System& s, bool reduce) {
  const dem::Particles& q = s.particles();
  std::vector<double> mine(21, 0.0);
  const Vec3 h = s.history().find(q, s.neighbours(), 5, 9);
  for (int e = 0; e < 3; ++e) mine[static_cast<std::size_t>(e)] = h[e];
  for (std::size_t i = 0; i < q.n_owned; ++i) {
    const std::size_t at = q.id[i] == 5 ? 3 : 12;
    for (int e = 0; e < 3; ++e) {
      mine[at + static_cast<std::size_t>(e)] = q.force[i][e];
      mine[at + 3 + static_cast<std::size_t>(e)] = q.v[i][e];
      mine[at + 6 + static_cast<std::size_t>(e)] = q.omega[i][e];
    }
  }
  std::vector<double> all = mine;
  if (reduce) MPI_Allreduce(mine.data(), all.data(), static_cast<int>(mine.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  PairRun r;
  r.hist = {all[0], all[1], all[2]};
  r.f5 = {all[3], all[4], all[5]};
  r.v5 = {all[6], all[7], all[8]};
  r.w5 = {all[9], all[10], all[11]};
  r.v9 = {all[15], all[16], all[17]};
  r.w9 = {all[18], all[19], all[20]};
  r.rebuilds = s.rebuilds();
  return r;
}

TEST(ShearedHalo, PairAcrossTheSlidingFaceAndARankFaceKeepsItsHistory) {
  const Scene s = stacked_pair();
  dem::System serial(s.config, s.particles);
  Decomposed d = decompose(s);
  const int n_z = d.dec->grid()[2];
  // at the start the two particles are owned by the top and the bottom slab
  EXPECT_EQ(d.dec->owner_coord(2, s.particles.x[0].z), n_z - 1);
  EXPECT_EQ(d.dec->owner_coord(2, s.particles.x[1].z), 0);
  int owner_changes = 0, last_owner = -1, wraps = 0;
  double last_z = s.particles.x[0].z;
  for (int k = 0; k < 400; ++k) {
    serial.step();
    d.system->step();
    const dem::Particles& q = d.system->particles();
    int owner = -1;
    double z = 0.0;
    for (std::size_t i = 0; i < q.n_owned; ++i)
      if (q.id[i] == 5) owner = world_rank(), z = q.x[i].z;
    owner = static_cast<int>(max_over_ranks(owner));
    z = max_over_ranks(owner == world_rank() ? z : -1.0);
    if (last_owner >= 0 && owner != last_owner) ++owner_changes;
    if (z < last_z - 0.5 * s.config.box.length.z) ++wraps;
    last_owner = owner;
    last_z = z;
  }
  const PairRun ser = pair_state(serial, false), par = pair_state(*d.system, true);
  const auto rel = [](const Vec3& a, const Vec3& b) { return norm(a - b) / norm(b); };
  EXPECT_GE(wraps, 1) << "the pair should cross the sliding face";
  if (n_z > 1) {
    EXPECT_GE(owner_changes, 1) << "the pair should change process";
  }
  EXPECT_GT(par.rebuilds, 3u);
  ASSERT_GT(norm(ser.hist), 0.0) << "the pair should be in a loaded sticking contact";
  const double dh = rel(par.hist, ser.hist), df = rel(par.f5, ser.f5);
  const double dv = std::max(rel(par.v5, ser.v5), rel(par.v9, ser.v9));
  const double dw = std::max(rel(par.w5, ser.w5), rel(par.w9, ser.w9));
  EXPECT_LT(dh, 1e-12);  // measured at 1-4 ranks: 0 (bit for bit)
  EXPECT_LT(df, 1e-12);
  EXPECT_LT(dv, 1e-13);
  EXPECT_LT(dw, 1e-13);
  if (world_rank() == 0)
    std::printf("[ ranks %d grid %dx%dx%d ] stacked pair: %d wraps, %d process changes, %lu rebuilds; history %.2e "
                "force %.2e v %.2e omega %.2e (relative)\n",
                world_size(), d.dec->grid()[0], d.dec->grid()[1], d.dec->grid()[2], wraps, owner_changes,
                static_cast<unsigned long>(par.rebuilds), dh, df, dv, dw);
}

// ---- snapshots and checkpoints of a sheared run

const io::RunInfo kRun{"run-parallel-shear-test", "[scene]\nname = \"parallel shear\"\n", "0123456789abcdef", ""};

double rel_diff(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

// A snapshot written by every rank carries the serial writer's /shear group: the same rate,
// offset and layer count, and the whole box's T, stress and layer means to round-off; its
// particles are the serial run's.
TEST(ShearedIo, SnapshotCarriesTheSerialLeesEdwardsRecord) {
  const Scene s = sheared_scene();
  Decomposed d = decompose(s);
  dem::System serial(s.config, s.particles);
  d.system->run(70);
  serial.run(70);
  std::vector<dem::PairForce> pairs_par, pairs_ser;
  d.system->step_and_record(pairs_par);
  serial.step_and_record(pairs_ser);
  const SharedDir dir("snapshot");
  const fs::path file = dir.path / "snapshot.h5";
  write_snapshot(*d.dec, file, io::make_snapshot(*d.system, pairs_par, kRun));
  const io::Snapshot want = io::make_snapshot(serial, pairs_ser, kRun);
  ASSERT_TRUE(want.shear);
  const io::Snapshot got = io::read_snapshot(file);  // the serial reader, on every rank
  ASSERT_TRUE(got.shear) << "no /shear group";
  const io::ShearRecord &a = *got.shear, &b = *want.shear;
  EXPECT_EQ(a.rate, b.rate);
  EXPECT_EQ(a.offset, b.offset);
  ASSERT_EQ(a.layer_mean_cx.size(), b.layer_mean_cx.size());
  double worst = std::max({rel_diff(a.temperature, b.temperature), rel_diff(a.pressure, b.pressure),
                           rel_diff(a.shear_stress, b.shear_stress), rel_diff(a.temperature_local, b.temperature_local)});
  double s_scale = 0.0, c_scale = 0.0;
  for (std::size_t k = 0; k < 9; ++k) s_scale = std::max(s_scale, std::abs(b.stress_contact[k]) + std::abs(b.stress_kinetic[k]));
  for (const double c : b.layer_mean_cx) c_scale = std::max(c_scale, std::abs(c));
  for (std::size_t k = 0; k < 9; ++k) {
    worst = std::max(worst, std::abs(a.stress_contact[k] - b.stress_contact[k]) / s_scale);
    worst = std::max(worst, std::abs(a.stress_kinetic[k] - b.stress_kinetic[k]) / s_scale);
  }
  double layers = 0.0;
  for (std::size_t k = 0; k < b.layer_mean_cx.size(); ++k)
    layers = std::max(layers, std::abs(a.layer_mean_cx[k] - b.layer_mean_cx[k]) / c_scale);
  EXPECT_LT(worst, 1e-12);  // measured at 1-4 ranks: <= 1.3e-15, layer means <= 9.5e-16
  EXPECT_LT(layers, 1e-12);
  // the particles: every one, wrapped into the box as the serial snapshot's
  ASSERT_EQ(got.id, want.id);
  double dx = 0.0, dv = 0.0, v2 = 0.0;
  for (std::size_t i = 0; i < want.id.size(); ++i) v2 += norm2(want.velocity[i]);
  const double v_rms = std::sqrt(v2 / static_cast<double>(want.id.size()));
  for (std::size_t i = 0; i < want.id.size(); ++i) {
    const State g = nearest_image({want.position[i], want.velocity[i], {}}, {got.position[i], got.velocity[i], {}},
                                  s.config.box, serial.particles().shear);
    dx = std::max(dx, norm(g.x - want.position[i]) / s.config.box.length.x);
    dv = std::max(dv, norm(g.v - want.velocity[i]) / v_rms);
    for (int e = 0; e < 3; ++e) {
      EXPECT_GE(got.position[i][e], 0.0);
      EXPECT_LT(got.position[i][e], s.config.box.length[e]);
    }
  }
  EXPECT_LT(dx, 1e-12);
  EXPECT_LT(dv, 1e-10);
  EXPECT_EQ(got.contacts.size(), want.contacts.size());
  if (world_rank() == 0)
    std::printf("[ ranks %d ] snapshot /shear: T, p, tau, stress %.2e, layer means %.2e of the serial record; "
                "particles x %.2e v %.2e\n",
                world_size(), worst, layers, dx, dv);
}

// A checkpoint written on N ranks carries the serial root attributes shear_offset and
// shear_velocity (the serial reader reads them), and resumes on M = 1 .. N ranks: 60 steps on,
// the run agrees with the uninterrupted one to round-off (the restart rebuilds at another
// step, so forces are summed in another order and the offset is wrapped there).
TEST(ShearedIo, CheckpointResumesOnMRanksToRoundOff) {
  const Scene s = sheared_scene();
  const SharedDir dir("checkpoint");
  const fs::path file = dir.path / "checkpoint.h5";
  Decomposed on = decompose(s);
  on.system->run(45);
  write_checkpoint(*on.dec, file, io::checkpoint_data(*on.system, kRun));
  const dem::ShearImages written = on.system->particles().shear;
  const double time = on.system->time();
  const std::uint64_t step = on.system->steps();
  {
    const io::Checkpoint c = io::read_checkpoint(file);  // the serial reader
    EXPECT_EQ(c.particles.shear.offset, written.offset);
    EXPECT_EQ(c.particles.shear.velocity, written.velocity);
    EXPECT_EQ(c.particles.n_owned, s.particles.n_owned);
  }
  constexpr int after = 60;
  on.system->run(after);
  const auto uninterrupted = gather(&on.system->particles());
  const auto springs = gather_history(on.system.get());
  const dem::ShearImages end = on.system->particles().shear;
  ASSERT_GT(springs.size(), 50u);
  for (int m = 1; m <= world_size(); ++m) {
    SCOPED_TRACE("written on " + std::to_string(world_size()) + " ranks, resumed on " + std::to_string(m));
    const FirstRanks readers(m);
    std::unique_ptr<dem::System> resumed;
    if (readers.in()) {
      auto dec = std::make_shared<const Decomposition>(readers.comm, s.config.box.length, std::array<int, 3>{0, 0, 0},
                                                       std::array<int, 3>{0, 0, 0}, nullptr, true);
      const io::Checkpoint c = read_checkpoint(*dec, file);
      EXPECT_EQ(c.particles.shear.offset, written.offset);
      EXPECT_EQ(c.particles.shear.velocity, written.velocity);
      resumed = std::make_unique<dem::System>(restore_system(s.config, c, std::make_shared<MpiHalo>(dec, s.config.box)));
      EXPECT_EQ(resumed->time(), time);
      EXPECT_EQ(resumed->steps(), step);
      resumed->run(after);
    }
    const auto continued = gather(resumed ? &resumed->particles() : nullptr);
    const auto continued_springs = gather_history(resumed.get());
    // the offset grows by the same dt gamma_dot L_z per step: equal modulo L_x to round-off
    double offset = resumed ? resumed->particles().shear.offset : -1.0;
    offset = max_over_ranks(offset);
    const double lx = s.config.box.length.x;
    const double d_offset = std::abs(std::remainder(offset - end.offset, lx)) / lx;
    EXPECT_LT(d_offset, 1e-14);
    dem::ShearImages at_end = end;
    at_end.offset = offset;  // compare through the resumed run's images
    // measured at 1-4 ranks, every M: 6.6e-16, 4e-14, 1.3e-13 and springs 5.6e-14
    const Deviation dev = compare(continued, uninterrupted, s.config.box, at_end);
    EXPECT_LT(dev.x, 1e-13);
    EXPECT_LT(dev.v, 1e-11);
    EXPECT_LT(dev.omega, 1e-11);
    EXPECT_EQ(continued_springs.size(), springs.size());
    double dh = 0, h_max = 0;
    for (const auto& [key, h] : springs) {
      const auto it = continued_springs.find(key);
      if (it == continued_springs.end()) {
        ADD_FAILURE() << "spring " << (key >> 32) << "-" << (key & 0xffffffffu) << " lost";
        continue;
      }
      dh = std::max(dh, norm(it->second - h));
      h_max = std::max(h_max, norm(h));
    }
    EXPECT_LT(dh, 1e-10 * h_max);
    if (world_rank() == 0)
      std::printf("[ restart  ] %d -> %d ranks: after %d steps offset %.1e of L_x, |dx|/L %.1e, |dv|/v_rms %.1e, "
                  "|dw|/w_rms %.1e, |dh|/h_max %.1e over %zu springs\n",
                  world_size(), m, after, d_offset, dev.x, dev.v, dev.omega, dh / h_max, springs.size());
  }
}

// A Lees-Edwards offset that differs on one rank is the same clear error on every rank: for
// the System (its images would not meet), a snapshot and a checkpoint (nothing written).
TEST(ShearedIo, AnotherOffsetOnOneRankIsTheSameErrorOnEveryRank) {
  const Scene s = sheared_scene();
  const int last = world_size() - 1;
  const bool odd = world_size() > 1 && world_rank() == last;  // the rank given another offset
  {
    const auto dec = std::make_shared<const Decomposition>(MPI_COMM_WORLD, s.config.box.length,
                                                           std::array<int, 3>{0, 0, 0}, std::array<int, 3>{0, 0, 0},
                                                           nullptr, true);
    dem::Particles mine = s.particles;
    keep_owned(mine, *dec, s.config.box);
    if (odd) mine.shear.offset += 1e-9;
    if (world_size() > 1) {
      EXPECT_THROW(dem::System(s.config, std::move(mine), std::make_shared<MpiHalo>(dec, s.config.box)),
                   std::invalid_argument);
    }
  }
  Decomposed d = decompose(s);
  std::vector<dem::PairForce> pairs;
  d.system->step_and_record(pairs);
  const SharedDir dir("bad");
  io::Snapshot snap = io::make_snapshot(*d.system, pairs, kRun);
  io::CheckpointData data = io::checkpoint_data(*d.system, kRun);
  if (odd) snap.shear->offset += 1e-9, data.shear.offset += 1e-9;
  const fs::path snap_file = dir.path / "snapshot.h5", ck_file = dir.path / "checkpoint.h5";
  if (world_size() == 1) {  // nothing differs: both are written
    write_snapshot(*d.dec, snap_file, snap);
    write_checkpoint(*d.dec, ck_file, data);
    EXPECT_TRUE(fs::exists(snap_file));
    EXPECT_TRUE(fs::exists(ck_file));
    return;
  }
  const std::string rank = " on rank " + std::to_string(last) + " differ from rank 0's";
  try {
    write_snapshot(*d.dec, snap_file, snap);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the snapshot's Lees-Edwards rate and image offset" + rank), std::string::npos)
        << e.what();
  }
  try {
    write_checkpoint(*d.dec, ck_file, data);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the checkpoint's Lees-Edwards image offset and speed" + rank), std::string::npos)
        << e.what();
  }
  MPI_Barrier(MPI_COMM_WORLD);
  EXPECT_FALSE(fs::exists(snap_file));
  EXPECT_FALSE(fs::exists(ck_file));
}

// A rank that owns no particle (the middle slab of the stacked pair at 3 ranks) writes its part
// of a sheared snapshot; the file's /shear is the serial record of the whole box.
TEST(ShearedIo, ARankWithoutParticlesWritesTheWholeBoxRecord) {
  const Scene s = stacked_pair();
  Decomposed d = decompose(s);
  dem::System serial(s.config, s.particles);
  std::vector<dem::PairForce> pairs, pairs_ser;
  d.system->step_and_record(pairs);
  serial.step_and_record(pairs_ser);
  const double empty = sum_over_world(d.system->particles().n_owned == 0 ? 1.0 : 0.0);
  if (world_size() == 3) {
    EXPECT_EQ(empty, 1.0);
  }
  const SharedDir dir("empty");
  write_snapshot(*d.dec, dir.path / "snapshot.h5", io::make_snapshot(*d.system, pairs, kRun));
  const io::Snapshot got = io::read_snapshot(dir.path / "snapshot.h5");
  const io::ShearRecord want = io::make_shear_record(serial, pairs_ser);
  ASSERT_TRUE(got.shear);
  EXPECT_EQ(got.n_particles(), 2u);
  EXPECT_EQ(got.shear->layer_mean_cx.size(), want.layer_mean_cx.size());
  EXPECT_LT(rel_diff(got.shear->temperature, want.temperature), 1e-12);
  EXPECT_LT(rel_diff(got.shear->shear_stress, want.shear_stress), 1e-12);
  EXPECT_LT(rel_diff(got.shear->pressure, want.pressure), 1e-12);
}

}  // namespace
}  // namespace cgcm::parallel
