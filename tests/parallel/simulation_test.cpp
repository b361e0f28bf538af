// A scene's Simulation over the decomposition (parallel::distribute, issue 15), at 1, 2, 3
// and 4 ranks: the gas-fluidized tiny scene of the profile tests (8 x 8 x 24 d, 4 x 4 x 12
// gas cells, ~590 particles, friction and rotation) and a granular gas without gas, each
// stepped serially on every rank and decomposed, compared by particle id and gas cell.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <cmath>
#include <map>
#include <vector>

#include "solver/io/run_info.hpp"
#include "solver/parallel/distributed_simulation.hpp"
#include "solver/parallel/initial_state.hpp"
#include "solver/parallel/parallel_io.hpp"
#include "solver/simulation/gas_checkpoint.hpp"
#include "solver/scene/scene_error.hpp"
#include "solver/scene/scene_reader.hpp"
#include "solver/simulation/system_builder.hpp"
#include "solver/simulation/simulation.hpp"
#include "tests/parallel/mpi_test_util.hpp"

namespace cgcm::parallel {
namespace {

using test::allgather, test::max_over_ranks;

struct Errors {
  double x = 0.0, v = 0.0, omega = 0.0, u_g = 0.0, p_g = 0.0, phi = 0.0;
  std::size_t particles = 0;
};

// Largest differences of the decomposed state from the serial one: positions relative to the
// box height, velocities and spins to their rms, gas fields to their largest |value|.
Errors compare(const simulation::Simulation& serial, const simulation::Simulation& dist) {
  const dem::Particles& b = dist.dem().particles();
  std::vector<double> mine;
  for (std::size_t i = 0; i < b.n_owned; ++i)
    mine.insert(mine.end(), {static_cast<double>(b.id[i]), b.x[i].x, b.x[i].y, b.x[i].z, b.v[i].x, b.v[i].y, b.v[i].z,
                             b.omega[i].x, b.omega[i].y, b.omega[i].z});
  const std::vector<double> all = allgather(mine);
  const dem::Particles& s = serial.dem().particles();
  std::map<std::uint32_t, std::size_t> at;
  double v2 = 0.0, w2 = 0.0;
  for (std::size_t i = 0; i < s.n_owned; ++i) {
    at[s.id[i]] = i;
    v2 += dot(s.v[i], s.v[i]);
    w2 += dot(s.omega[i], s.omega[i]);
  }
  const double vrms = std::sqrt(v2 / static_cast<double>(s.n_owned)), wrms = std::sqrt(w2 / static_cast<double>(s.n_owned));
  const dem::PeriodicBox& box = serial.dem().box();
  Errors e;
  e.particles = all.size() / 10;
  for (std::size_t k = 0; k + 10 <= all.size(); k += 10) {
    const std::size_t i = at.at(static_cast<std::uint32_t>(all[k]));
    e.x = std::max(e.x, norm(box.minimum_image({all[k + 1], all[k + 2], all[k + 3]}, s.x[i])) / box.length[2]);
    e.v = std::max(e.v, norm(Vec3{all[k + 4], all[k + 5], all[k + 6]} - s.v[i]) / vrms);
    e.omega = std::max(e.omega, norm(Vec3{all[k + 7], all[k + 8], all[k + 9]} - s.omega[i]) / (wrms > 0.0 ? wrms : 1.0));
  }
  if (serial.has_gas()) {
    const auto gs = serial.gas_output(), gd = dist.gas_output();
    auto scale = [](const std::vector<double>& f) {
      double m = 0.0;
      for (double x : f) m = std::max(m, std::abs(x));
      return m > 0.0 ? m : 1.0;
    };
    const double su = scale(gs.u_g), sp = scale(gs.p_g), sf = scale(gs.phi);
    std::size_t c = 0;
    for (std::size_t k = 0; k < gd.n[2]; ++k)
      for (std::size_t j = 0; j < gd.n[1]; ++j)
        for (std::size_t i = 0; i < gd.n[0]; ++i, ++c) {
          const std::size_t g = (gd.first[0] + i) + gs.n[0] * ((gd.first[1] + j) + gs.n[1] * (gd.first[2] + k));
          for (std::size_t d = 0; d < 3; ++d) e.u_g = std::max(e.u_g, std::abs(gd.u_g[3 * c + d] - gs.u_g[3 * g + d]) / su);
          e.p_g = std::max(e.p_g, std::abs(gd.p_g[c] - gs.p_g[g]) / sp);
          e.phi = std::max(e.phi, std::abs(gd.phi[c] - gs.phi[g]) / sf);
        }
  }
  return {max_over_ranks(e.x), max_over_ranks(e.v), max_over_ranks(e.omega), max_over_ranks(e.u_g), max_over_ranks(e.p_g), max_over_ranks(e.phi),
          e.particles};
}

// The initial state is built on rank 0 alone and scattered (initial_state.hpp): each process
// gets exactly its share of the serial build, every field bit for bit and in the serial order
// (what keep_owned leaves of the whole list), and a scene that cannot be built is the same
// SceneError on every process.
TEST(DistributedSimulation, InitialParticlesAreEachProcessShareOfTheSerialBuild) {
  for (const char* file : {"/tests/reproduce/tiny_fluidization.toml", "/reproduce/scenes/dem/granular_gas_phi0.3.toml"}) {
    const scene::Scene scene = scene::read_scene(std::string(CGCM_SOURCE_DIR) + file);
    const auto dec = decompose(scene, MPI_COMM_WORLD);
    dem::Particles expected = simulation::build_system(scene).particles();
    keep_owned(expected, *dec, simulation::make_system_config(scene).box);
    dem::Particles got = initial_particles(scene, *dec);
    ASSERT_EQ(got.n_owned, expected.n_owned) << file;
    ASSERT_EQ(got.size(), got.n_owned);
    EXPECT_EQ(got.x, expected.x);
    EXPECT_EQ(got.v, expected.v);
    EXPECT_EQ(got.omega, expected.omega);
    EXPECT_EQ(got.force, expected.force);
    EXPECT_EQ(got.torque, expected.torque);
    EXPECT_EQ(got.radius, expected.radius);
    EXPECT_EQ(got.mass, expected.mass);
    EXPECT_EQ(got.inv_mass, expected.inv_mass);
    EXPECT_EQ(got.inv_inertia, expected.inv_inertia);
    EXPECT_EQ(got.id, expected.id);
    EXPECT_EQ(got.material, expected.material);
    EXPECT_EQ(got.external_force, expected.external_force);
    unsigned long mine = got.n_owned, total = 0;
    MPI_Allreduce(&mine, &total, 1, MPI_UNSIGNED_LONG, MPI_SUM, MPI_COMM_WORLD);
    EXPECT_EQ(total, simulation::build_system(scene).particles().n_owned);
  }
  scene::Scene bad = scene::read_scene(CGCM_SOURCE_DIR "/reproduce/scenes/dem/granular_gas_phi0.3.toml");
  bad.initial.phi = 0.9;  // beyond any packing: random sequential addition gives up
  const auto dec = decompose(bad, MPI_COMM_WORLD);
  EXPECT_THROW((void)initial_particles(bad, *dec), scene::SceneError);
}

// The scene's own pressure tolerance (1e-8) bounds the gas differences between the FFT-PCG and
// hypre solves; the particles see them through the drag.
TEST(DistributedSimulation, GasFluidizedSceneFollowsTheSerialRun) {
  const scene::Scene scene = scene::read_scene(CGCM_SOURCE_DIR "/tests/reproduce/tiny_fluidization.toml");
  simulation::Simulation serial(scene);
  DistributedSimulation dist = distribute(scene, MPI_COMM_WORLD);
  ASSERT_TRUE(dist.simulation->has_gas());
  const int intervals = 40;
  for (int k = 0; k < intervals; ++k) {
    serial.advance();
    dist.simulation->advance();
  }
  const Errors e = compare(serial, *dist.simulation);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf("after %d intervals: |dx| %.2e of L_z, |dv| %.2e, |domega| %.2e of rms; |du_g| %.2e, |dp_g| %.2e, |dphi| %.2e\n",
                intervals, e.x, e.v, e.omega, e.u_g, e.p_g, e.phi);
  EXPECT_EQ(e.particles, serial.dem().particles().n_owned);
  EXPECT_EQ(dist.simulation->dem().time(), serial.dem().time());
  EXPECT_LT(e.x, 1e-10);
  EXPECT_LT(e.v, 1e-6);
  EXPECT_LT(e.omega, 1e-6);
  EXPECT_LT(e.u_g, 1e-6);
  EXPECT_LT(e.p_g, 1e-6);
  EXPECT_LT(e.phi, 1e-10);
}

TEST(DistributedSimulation, DemOnlySceneFollowsTheSerialRun) {
  const scene::Scene scene = scene::read_scene(CGCM_SOURCE_DIR "/reproduce/scenes/dem/granular_gas_phi0.3.toml");
  simulation::Simulation serial(scene);
  DistributedSimulation dist = distribute(scene, MPI_COMM_WORLD);
  EXPECT_FALSE(dist.simulation->has_gas());
  for (int k = 0; k < 100; ++k) {
    serial.advance();
    dist.simulation->advance();
  }
  const Errors e = compare(serial, *dist.simulation);
  EXPECT_EQ(e.particles, serial.dem().particles().n_owned);
  EXPECT_LT(e.x, 1e-13);
  EXPECT_LT(e.v, 1e-10);
  EXPECT_LT(e.omega, 1e-10);
}

// T = (sum m |v|^2 - |sum m v|^2 / sum m) / (3 sum m) over every process's owned particles.
double temperature(const dem::Particles& p, MPI_Comm comm) {
  double local[5] = {0, 0, 0, 0, 0}, all[5] = {0, 0, 0, 0, 0};  // m v^2, m, m v (3)
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    local[0] += p.mass[i] * dot(p.v[i], p.v[i]);
    local[1] += p.mass[i];
    for (std::size_t d = 0; d < 3; ++d) local[2 + d] += p.mass[i] * p.v[i][d];
  }
  if (comm == MPI_COMM_NULL) std::copy(local, local + 5, all);
  else MPI_Allreduce(local, all, 5, MPI_DOUBLE, MPI_SUM, comm);
  return (all[0] - (all[2] * all[2] + all[3] * all[3] + all[4] * all[4]) / all[1]) / (3.0 * all[1]);
}

// Homogeneous cooling over a long run, to T/T0 ~ 0.06: T(t) of the decomposed run stays within
// the spread of serial runs from other seeds (the statistical bound the issue asks: a chaotic
// gas may part from the serial trajectory), measured at every sample as the largest relative
// distance of seeds 8 and 9 from seed 7's run; the bound is 3 times that spread plus 1 %.
// Measured at 2 ranks: 5e-10 from the serial run (the trajectories have not parted in 3000
// steps), spread 3.5e-2.
TEST(DistributedSimulation, HaffCoolingStaysWithinTheSerialSpread) {
  const char* file = CGCM_SOURCE_DIR "/reproduce/scenes/dem/granular_gas_phi0.3.toml";
  const int samples = 30, every = 100;
  auto series = [&](simulation::Simulation& sim, MPI_Comm comm) {
    std::vector<double> t;
    for (int k = 0; k < samples; ++k) {
      for (int s = 0; s < every; ++s) sim.advance();
      t.push_back(temperature(sim.dem().particles(), comm));
    }
    return t;
  };
  const scene::Scene scene = scene::read_scene(file, {"seed=7"});
  simulation::Simulation serial(scene);
  const std::vector<double> ref = series(serial, MPI_COMM_NULL);
  double spread = 0.0;
  for (const char* seed : {"seed=8", "seed=9"}) {
    simulation::Simulation other(scene::read_scene(file, {seed}));
    const std::vector<double> t = series(other, MPI_COMM_NULL);
    for (int k = 0; k < samples; ++k) spread = std::max(spread, std::abs(t[k] - ref[k]) / ref[k]);
  }
  DistributedSimulation dist = distribute(scene, MPI_COMM_WORLD);
  const std::vector<double> td = series(*dist.simulation, MPI_COMM_WORLD);
  double worst = 0.0;
  for (int k = 0; k < samples; ++k) worst = std::max(worst, std::abs(td[k] - ref[k]) / ref[k]);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf("cooling over %d steps: T/T0 %.3f; decomposed vs serial %.2e, seed spread %.2e\n", samples * every,
                ref.back() / temperature(simulation::Simulation(scene).dem().particles(), MPI_COMM_NULL), worst, spread);
  EXPECT_GT(spread, 0.0);
  EXPECT_LT(ref.back(), 0.8 * ref.front());  // it cools
  EXPECT_LE(worst, 3.0 * spread + 0.01);
}

// Moving the cut planes mid-run (rebalance, forced with threshold 0): the state is the same
// after the move, the load is no worse, and the run still follows the serial one.
TEST(DistributedSimulation, RebalanceMovesThePlanesAndTheRunContinues) {
  const scene::Scene scene = scene::read_scene(CGCM_SOURCE_DIR "/tests/reproduce/tiny_fluidization.toml");
  simulation::Simulation serial(scene);
  DistributedSimulation dist = distribute(scene, MPI_COMM_WORLD);
  for (int k = 0; k < 20; ++k) {
    serial.advance();
    dist.simulation->advance();
  }
  // the checkpoint this state is continued from, as a run writes it with a snapshot
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "cgcm_rebalance_test.h5";
  const io::RunInfo info{"rebalance-test", scene.text, "0"};
  std::optional<io::Checkpoint::Gas> gas = simulation::gas_checkpoint(dist.simulation->gas()->save_state());
  write_checkpoint(*dist.decomposition, file, io::checkpoint_data(dist.simulation->dem(), info, &*gas), {true, false});
  const Errors before = compare(serial, *dist.simulation);
  const Rebalance r = rebalance(scene, dist, file, 0.0, 0.0);
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  EXPECT_EQ(r.moved, ranks > 1 && dist.decomposition->grid()[static_cast<std::size_t>(r.axis)] > 1);
  EXPECT_LE(r.after, r.before + 1e-12);
  const Errors moved = compare(serial, *dist.simulation);
  EXPECT_EQ(moved.particles, serial.dem().particles().n_owned);
  EXPECT_LE(moved.x, before.x + 1e-15);  // the same state, now on other processes
  EXPECT_LE(moved.v, before.v + 1e-15);
  EXPECT_EQ(dist.simulation->dem().time(), serial.dem().time());
  for (int k = 0; k < 20; ++k) {
    serial.advance();
    dist.simulation->advance();
  }
  const Errors e = compare(serial, *dist.simulation);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) {
    std::printf("rebalance: moved %d along %d, load %.3f -> %.3f; 20 intervals on: |dx| %.2e, |dv| %.2e, |dp_g| %.2e\n",
                r.moved ? 1 : 0, r.axis, r.before, r.after, e.x, e.v, e.p_g);
    std::filesystem::remove(file);
  }
  EXPECT_LT(e.x, 1e-10);
  EXPECT_LT(e.v, 1e-6);
  EXPECT_LT(e.p_g, 1e-6);
}

}  // namespace
}  // namespace cgcm::parallel
