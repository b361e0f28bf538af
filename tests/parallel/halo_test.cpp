// The DEM over a domain decomposition (issue 15), one body per property, run at 1, 2, 3 and
// 4 ranks (tests/parallel/CMakeLists.txt). Every rank also runs the same scene serially
// (a test may afford the whole scene on each rank; a run never does), and the decomposed
// state, gathered by id, is compared with it.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/dem/granular_gas.hpp"
#include "solver/dem/observables.hpp"
#include "solver/dem/system.hpp"
#include "solver/parallel/decomposition.hpp"
#include "solver/parallel/mpi_halo.hpp"
#include "tests/parallel/mpi_test_util.hpp"

namespace cgcm::parallel {
namespace {

using test::allgather, test::world_size;

struct State {
  Vec3 x, v, omega;
};

// Every rank's owned particles, by id, on every rank (test only: O(N) per rank).
std::map<std::uint32_t, State> gather(const dem::Particles& p) {
  std::vector<double> mine;
  for (std::size_t i = 0; i < p.n_owned; ++i)
    mine.insert(mine.end(), {static_cast<double>(p.id[i]), p.x[i].x, p.x[i].y, p.x[i].z, p.v[i].x, p.v[i].y,
                             p.v[i].z, p.omega[i].x, p.omega[i].y, p.omega[i].z});
  const std::vector<double> all = allgather(mine);
  std::map<std::uint32_t, State> out;
  for (std::size_t k = 0; k + 10 <= all.size(); k += 10) {
    const auto id = static_cast<std::uint32_t>(all[k]);
    EXPECT_TRUE(out.emplace(id, State{{all[k + 1], all[k + 2], all[k + 3]},
                                      {all[k + 4], all[k + 5], all[k + 6]},
                                      {all[k + 7], all[k + 8], all[k + 9]}})
                    .second)
        << "particle id " << id << " is owned by two ranks";
  }
  return out;
}

// The active tangential histories (pair_key -> displacement from the smaller to the larger
// id) of every rank, on every rank; `remote` counts those whose partner is owned by another rank.
std::map<std::uint64_t, Vec3> gather_history(const dem::System& s, const Decomposition* dec, long* remote) {
  const dem::Particles& p = s.particles();
  const auto& first = s.neighbours().first();
  const auto& partner = s.neighbours().partner();
  std::vector<double> mine;
  long straddling = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for (std::uint32_t k = first[i]; k < first[i + 1]; ++k) {
      if (!s.history().active[k]) continue;
      const std::uint32_t j = partner[k], a = p.id[i], b = p.id[j];
      const Vec3 h = a < b ? s.history().values[k] : -s.history().values[k];
      mine.insert(mine.end(), {static_cast<double>(std::min(a, b)), static_cast<double>(std::max(a, b)), h.x, h.y, h.z});
      if (dec && j >= p.n_owned && !dec->owns(s.box().wrap(p.x[j]))) ++straddling;
    }
  MPI_Allreduce(&straddling, remote, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  const std::vector<double> all = allgather(mine);
  std::map<std::uint64_t, Vec3> out;
  for (std::size_t k = 0; k + 5 <= all.size(); k += 5)
    out[dem::pair_key(static_cast<std::uint32_t>(all[k]), static_cast<std::uint32_t>(all[k + 1]))] =
        Vec3{all[k + 2], all[k + 3], all[k + 4]};
  return out;
}

// A frictional, rotating granular gas at phi = 0.3 (with plain van der Waals when asked),
// fast enough and with a skin small enough that particles migrate every few tens of steps.
struct Scene {
  dem::SystemConfig config;
  dem::Particles particles;
};

Scene gas_scene(bool cohesive, std::size_t n_side = 12) {
  Scene s;
  s.particles = dem::granular_gas(n_side, 1e-4, 0.3, 2500.0, 2.0, 7, s.config.box);
  s.config.materials[0].density = 2500.0;
  s.config.materials[0].restitution = 0.7;
  s.config.max_impact_speed = 6.0;
  s.config.skin_fraction = 0.1;
  for (std::size_t i = 0; i < s.particles.n_owned; ++i)  // some spin, so that rotation matters
    s.particles.omega[i] = {1e4 * std::sin(static_cast<double>(i)), 1e4 * std::cos(2.0 * static_cast<double>(i)), 0.0};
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

Decomposed decompose(const Scene& scene, std::array<int, 3> grid = {0, 0, 0}, const Planes* planes = nullptr) {
  Decomposed d;
  d.dec = std::make_shared<const Decomposition>(MPI_COMM_WORLD, scene.config.box.length, grid,
                                                std::array<int, 3>{0, 0, 0}, planes);
  d.halo = std::make_shared<MpiHalo>(d.dec, scene.config.box);
  dem::Particles mine = scene.particles;
  keep_owned(mine, *d.dec, scene.config.box);
  d.system = std::make_unique<dem::System>(scene.config, std::move(mine), d.halo);
  return d;
}

Vec3 total_momentum(const dem::Particles& p) {
  const Vec3 m = dem::momentum(p);
  Vec3 sum{};
  MPI_Allreduce(&m, &sum, 3, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return sum;
}

// Largest |difference| of the decomposed state from the serial one, relative to the box
// (positions), to the rms speed (velocities) and to the rms spin (angular velocities).
struct Deviation {
  double x = 0, v = 0, omega = 0;
};

Deviation compare(const std::map<std::uint32_t, State>& parallel, const dem::System& serial) {
  const dem::Particles& p = serial.particles();
  double v2 = 0, w2 = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) v2 += norm2(p.v[i]), w2 += norm2(p.omega[i]);
  const auto n = static_cast<double>(p.n_owned);
  const double v_rms = std::sqrt(v2 / n), w_rms = std::sqrt(w2 / n);
  Deviation dev;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const auto it = parallel.find(p.id[i]);
    if (it == parallel.end()) {
      ADD_FAILURE() << "particle id " << p.id[i] << " is missing from the decomposed run";
      continue;
    }
    // compare positions as periodic images: the two runs wrap at different rebuilds
    const Vec3 dx = serial.box().minimum_image(it->second.x, p.x[i]);
    dev.x = std::max(dev.x, norm(dx) / serial.box().length.x);
    dev.v = std::max(dev.v, norm(it->second.v - p.v[i]) / v_rms);
    dev.omega = std::max(dev.omega, norm(it->second.omega - p.omega[i]) / w_rms);
  }
  return dev;
}

TEST(ProcessorGrid, MinimisesTheSubdomainFaceArea) {
  EXPECT_EQ(choose_grid(1, {1, 1, 1}), (std::array<int, 3>{1, 1, 1}));
  EXPECT_EQ(choose_grid(2, {1, 1, 4}), (std::array<int, 3>{1, 1, 2}));  // cut the long axis
  EXPECT_EQ(choose_grid(4, {1, 1, 1}), (std::array<int, 3>{1, 2, 2}));  // ties: fewest cuts along x, then y
  EXPECT_EQ(choose_grid(8, {1, 1, 1}), (std::array<int, 3>{2, 2, 2}));
  EXPECT_EQ(choose_grid(16, {1, 1, 4}), (std::array<int, 3>{1, 2, 8}));  // a tie with 2 x 2 x 4
  EXPECT_EQ(choose_grid(12, {1, 1, 4}), (std::array<int, 3>{1, 2, 6}));
  EXPECT_EQ(choose_grid(7, {1, 1, 1}), (std::array<int, 3>{1, 1, 7}));
  EXPECT_THROW((void)choose_grid(0, {1, 1, 1}), std::invalid_argument);
}

TEST(Decomposition, EveryPositionHasExactlyOneOwner) {
  const Vec3 box{1.0, 0.7, 3.0};
  const Decomposition dec(MPI_COMM_WORLD, box);
  long mine = 0, total = 0;
  const int n = 31;  // includes points on the cut planes k L / n_d
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) mine += dec.owns({box.x * i / n, box.y * j / n, box.z * k / n}) ? 1 : 0;
  for (int d = 0; d < 3; ++d) mine += dec.owns({dec.plane(0, 1) * (d == 0), dec.plane(1, 1) * (d == 1), 0.0});
  MPI_Allreduce(&mine, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(total, long{n} * n * n + 3);
}

// With a gas grid the cut planes lie on cell faces and every cell has exactly one owner.
TEST(Decomposition, PlanesOnGasCellFacesShareTheCells) {
  const std::array<int, 3> cells{5, 7, 11};
  const Vec3 box{5 * 0.3, 7 * 0.3, 11 * 0.3};
  const Decomposition dec(MPI_COMM_WORLD, box, {0, 0, 0}, cells);
  long mine = 1, total = 0;
  for (int d = 0; d < 3; ++d) {
    const auto [first, last] = dec.cell_range(d);
    EXPECT_LT(first, last);
    mine *= last - first;
    EXPECT_DOUBLE_EQ(dec.subdomain().lo[d], first * 0.3);
    EXPECT_DOUBLE_EQ(dec.subdomain().hi[d], last * 0.3);
  }
  MPI_Allreduce(&mine, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(total, 5L * 7 * 11);
  EXPECT_THROW((void)choose_grid(4, box, {1, 1, 3}), std::invalid_argument);
  EXPECT_EQ(choose_grid(4, {1, 1, 1}, {1, 8, 8}), (std::array<int, 3>{1, 2, 2}));
}

TEST(Decomposition, AGridThatDoesNotHoldTheProcessesIsAClearError) {
  const int n = world_size();
  EXPECT_THROW(Decomposition(MPI_COMM_WORLD, {1, 1, 1}, {n + 1, 1, 1}), std::invalid_argument);
}

TEST(Halo, SubdomainsNarrowerThanTheGhostRangeAreAClearError) {
  Scene s = gas_scene(false, 4);  // L = 4.8 d; ghost range d + 1.5 d
  s.config.skin_fraction = 1.5;
  try {
    const Decomposed d = decompose(s, {world_size(), 1, 1});
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("along x"), std::string::npos) << e.what();
  }
}

// Count, mass and momentum through migration across rank faces and periodic faces at once:
// count and mass exactly, momentum to round-off (no gravity, no external force).
TEST(Halo, MigrationConservesCountMassAndMomentum) {
  const Scene s = gas_scene(true);
  Decomposed d = decompose(s);
  const double m_total = d.halo->sum_over_ranks(dem::total_mass(d.system->particles()));
  const Vec3 p0 = total_momentum(d.system->particles());
  double scale = 0.0;  // sum of m |v|: the size of the round-off
  for (std::size_t i = 0; i < d.system->particles().n_owned; ++i)
    scale += d.system->particles().mass[i] * norm(d.system->particles().v[i]);
  scale = d.halo->sum_over_ranks(scale);
  std::uint64_t migrated = 0;
  for (int block = 0; block < 6; ++block) {
    d.system->run(100);
    migrated += d.halo->traffic().migrated;
    d.halo->reset_traffic();
    const double count = d.halo->sum_over_ranks(static_cast<double>(d.system->particles().n_owned));
    EXPECT_EQ(count, static_cast<double>(s.particles.n_owned));
    EXPECT_EQ(gather(d.system->particles()).size(), s.particles.n_owned);
    EXPECT_NEAR(d.halo->sum_over_ranks(dem::total_mass(d.system->particles())), m_total, 1e-14 * m_total);
    const Vec3 p = total_momentum(d.system->particles());
    EXPECT_LT(norm(p - p0), 1e-13 * scale) << "after " << d.system->steps() << " steps";
  }
  const double moved = d.halo->sum_over_ranks(static_cast<double>(migrated));
  if (world_size() > 1) {
    EXPECT_GT(moved, 100.0) << "the test must move particles between ranks";
  }
  EXPECT_GT(d.system->rebuilds(), 5u);
}

// The decomposed run follows the serial one to round-off over 100 steps (summation order
// differs: pairs across a rank face add their force to a ghost, folded later): positions
// within 1e-12 of the box, velocities and spins within 1e-9 of their rms, with several
// rebuilds, migrations and contacts straddling rank faces on the way.
void expect_serial_agreement(bool cohesive, std::array<int, 3> grid, const Planes* planes = nullptr) {
  const Scene s = gas_scene(cohesive);
  Decomposed d = decompose(s, grid, planes);
  dem::System serial(s.config, s.particles);
  for (int block = 0; block < 4; ++block) {
    d.system->run(25);
    serial.run(25);
  }
  EXPECT_EQ(d.system->steps(), serial.steps());
  EXPECT_EQ(d.system->rebuilds(), serial.rebuilds());
  EXPECT_GT(serial.rebuilds(), 2u);
  const Deviation dev = compare(gather(d.system->particles()), serial);
  EXPECT_LT(dev.x, 1e-12);
  EXPECT_LT(dev.v, 1e-9);
  EXPECT_LT(dev.omega, 1e-9);
  long remote = 0, unused = 0;
  const auto h_par = gather_history(*d.system, d.dec.get(), &remote);
  const auto h_ser = gather_history(serial, nullptr, &unused);
  EXPECT_GT(h_ser.size(), 50u);
  EXPECT_EQ(h_par.size(), h_ser.size());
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
  if (world_size() > 1) {
    EXPECT_GT(remote, 0) << "no contact straddles a rank face";
  }
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf("[ ranks %d grid %dx%dx%d ] deviation x %.2e v %.2e omega %.2e history %.2e; %ld straddling contacts\n",
                world_size(), d.dec->grid()[0], d.dec->grid()[1], d.dec->grid()[2], dev.x, dev.v, dev.omega,
                largest > 0 ? worst / largest : 0.0, remote);
}

TEST(Halo, FrictionalGasAgreesWithTheSerialRun) { expect_serial_agreement(false, {0, 0, 0}); }
TEST(Halo, CohesiveGasAgreesWithTheSerialRun) { expect_serial_agreement(true, {0, 0, 0}); }
// every rank along z, then along y: the relayed edge ghosts of other axes
TEST(Halo, AgreesWithTheSerialRunOnEveryAxis) {
  expect_serial_agreement(true, {1, 1, world_size()});
  expect_serial_agreement(true, {1, world_size(), 1});
  if (world_size() == 4) expect_serial_agreement(false, {2, 2, 1});  // corners relayed x -> y
}

// Uneven cut planes (as a load balancer moves them): z slabs of widths growing like k^1.5.
TEST(Halo, AgreesWithTheSerialRunWithUnevenPlanes) {
  const int n = world_size();
  const double lz = gas_scene(false).config.box.length.z;
  Planes planes = even_planes({1, 1, n}, gas_scene(false).config.box.length, {0, 0, 0});
  for (int k = 1; k < n; ++k) planes.at[2][static_cast<std::size_t>(k)] = lz * std::pow(double(k) / n, 1.5);
  expect_serial_agreement(true, {1, 1, n}, &planes);
  Planes bad = planes;
  bad.at[2].back() = 0.5 * lz;  // does not end at L_z
  EXPECT_THROW(Decomposition(MPI_COMM_WORLD, gas_scene(false).config.box.length, {1, 1, n}, {0, 0, 0}, &bad),
               std::invalid_argument);
}

}  // namespace
}  // namespace cgcm::parallel
