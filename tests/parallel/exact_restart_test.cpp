// Same-N restart of a decomposed run bit for bit (issue 15), at 1, 2 and 3 ranks: a run's
// checkpoint (parallel::write_run_checkpoint, with every process's exact state) is written
// to a file, a NEW Simulation is made from the file on the same ranks (resume_exact: the
// stored grid and planes, System::restore with the halo, the gas and the pressure solver's
// hierarchy put back), and both step on. On every process, the two states are compared
// entry for entry in storage order, every field byte for byte (owned and ghost entries,
// neighbour list, histories, counters, the gas state and the pressure solver's kept state):
// right after the restore and after more steps with rebuilds and gas steps. Scenes: a
// granular gas without gas, the gas-fluidized tiny scene, a Lees-Edwards shear; checkpoints
// at a rebuild step and at a step without one, and right after moving the cut planes.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

#include "solver/io/checkpoint.hpp"
#include "solver/io/error.hpp"
#include "solver/io/run_info.hpp"
#include "solver/parallel/distributed_simulation.hpp"
#include "solver/parallel/gas_distribution.hpp"
#include "solver/parallel/parallel_io.hpp"
#include "solver/scene/scene_reader.hpp"
#include "solver/simulation/gas_checkpoint.hpp"
#include "solver/simulation/system_builder.hpp"
#include "tests/parallel/mpi_test_util.hpp"

namespace cgcm::parallel {
namespace {

namespace fs = std::filesystem;
using test::SharedDir, test::world_rank, test::world_size;

scene::Scene read(const char* file) { return scene::read_scene(std::string(CGCM_SOURCE_DIR) + file); }

// ---- comparing two states byte for byte

template <class T>
bool same(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The first part in which this process's states differ ("" when every byte is the same).
std::string difference(const DistributedSimulation& a, const DistributedSimulation& b) {
  const dem::SystemState s = a.simulation->dem().save_state(), t = b.simulation->dem().save_state();
  const dem::Particles &p = s.particles, &q = t.particles;
  const std::vector<std::pair<const char*, bool>> parts = {
      {"n_owned", p.n_owned == q.n_owned},
      {"x", same(p.x, q.x)},
      {"v", same(p.v, q.v)},
      {"omega", same(p.omega, q.omega)},
      {"force", same(p.force, q.force)},
      {"torque", same(p.torque, q.torque)},
      {"radius", same(p.radius, q.radius)},
      {"mass", same(p.mass, q.mass)},
      {"inv_mass", same(p.inv_mass, q.inv_mass)},
      {"inv_inertia", same(p.inv_inertia, q.inv_inertia)},
      {"id", same(p.id, q.id)},
      {"material", same(p.material, q.material)},
      {"external_force", same(p.external_force, q.external_force)},
      {"ghost_owner", same(p.ghost_owner, q.ghost_owner)},
      {"ghost_shift", same(p.ghost_shift, q.ghost_shift)},
      {"shear offset and speed", same(p.shear.offset, q.shear.offset) && same(p.shear.velocity, q.shear.velocity)},
      {"nl_first", same(s.nl_first, t.nl_first)},
      {"nl_partner", same(s.nl_partner, t.nl_partner)},
      {"history_values", same(s.history_values, t.history_values)},
      {"history_active", same(s.history_active, t.history_active)},
      {"time", same(s.time, t.time)},
      {"displacement_bound", same(s.displacement_bound, t.displacement_bound)},
      {"steps and rebuilds", s.steps == t.steps && s.rebuilds == t.rebuilds},
      {"dt and skin", same(s.dt, t.dt) && same(s.skin, t.skin)},
      {"cut planes", a.decomposition->planes().at == b.decomposition->planes().at}};
  for (const auto& [what, ok] : parts)
    if (!ok) return what;
  if (a.simulation->has_gas() != b.simulation->has_gas()) return "gas";
  if (!a.simulation->has_gas()) return "";
  const gas::GasState g = a.simulation->gas()->save_state(), h = b.simulation->gas()->save_state();
  for (std::size_t d = 0; d < 3; ++d)
    if (!same(g.u[d], h.u[d]) || !same(g.eps_f[d], h.eps_f[d]) || !same(g.h_prev[d], h.h_prev[d])) return "gas faces";
  if (!same(g.p, h.p) || !same(g.eps_c, h.eps_c)) return "gas cells";
  if (!same(g.rho_bar, h.rho_bar) || !same(g.dt_prev, h.dt_prev) || !same(g.time, h.time) || g.steps != h.steps)
    return "gas scalars";
  if (!same(a.gas->pressure_state(), b.gas->pressure_state())) return "pressure solver state";
  return "";
}

// Every process's states the same; `when` names the moment in a failure.
void expect_same(const DistributedSimulation& a, const DistributedSimulation& b, const std::string& when) {
  const std::string d = difference(a, b);
  EXPECT_EQ(d, "") << when << ": rank " << world_rank() << " differs first in " << d;
  int bad = d.empty() ? 0 : 1, any = 0;
  MPI_Allreduce(&bad, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  EXPECT_EQ(any, 0) << when << ": some rank differs";
}

// One advance at a time until `steps` DEM steps are done and the last advance did (rebuild)
// or did not rebuild the neighbour list; returns whether it did.
bool advance_to(simulation::Simulation& sim, std::uint64_t steps, bool rebuild) {
  for (;;) {
    const std::uint64_t before = sim.dem().rebuilds();
    sim.advance();
    const bool did = sim.dem().rebuilds() != before;
    if (sim.dem().steps() >= steps && did == rebuild) return did;
  }
}

const io::RunInfo kRun{"exact-restart-test", "[scene]\n", "0"};

// The run `uninterrupted` checkpointed to `file`, a new one made from the file; both step on
// `more` advances, compared right after the restore and at the end. Returns the rebuilds and
// the gas steps of the continuation.
struct Continued {
  std::uint64_t rebuilds = 0;
  std::size_t gas_steps = 0;
};
Continued restart_and_compare(const scene::Scene& scene, DistributedSimulation& uninterrupted, const fs::path& file,
                              int more, const std::string& what) {
  write_run_checkpoint(uninterrupted, file, kRun, {true, false});
  std::optional<ExactResume> r = resume_exact(scene, MPI_COMM_WORLD, file);
  EXPECT_TRUE(r.has_value()) << what << ": the checkpoint holds no exact state of these ranks";
  if (!r) return {};
  EXPECT_FALSE(r->snapshot);
  DistributedSimulation& resumed = r->parts;
  expect_same(uninterrupted, resumed, what + ", right after the restore");
  const std::uint64_t rebuilds = resumed.simulation->dem().rebuilds();
  const std::size_t gas_steps = resumed.simulation->gas() ? resumed.simulation->gas()->steps() : 0;
  for (int k = 0; k < more; ++k) {
    uninterrupted.simulation->advance();
    resumed.simulation->advance();
  }
  expect_same(uninterrupted, resumed, what + ", " + std::to_string(more) + " advances on");
  return {resumed.simulation->dem().rebuilds() - rebuilds,
          resumed.simulation->gas() ? resumed.simulation->gas()->steps() - gas_steps : 0};
}

TEST(ExactRestart, GranularGasContinuesBitForBit) {
  const scene::Scene scene = read("/reproduce/scenes/dem/granular_gas_phi0.3.toml");
  const SharedDir dir("dem");
  for (const bool at_rebuild : {false, true}) {
    DistributedSimulation run = distribute(scene, MPI_COMM_WORLD);
    advance_to(*run.simulation, 40, at_rebuild);
    const std::string what = at_rebuild ? "DEM, checkpoint at a rebuild step" : "DEM, checkpoint between rebuilds";
    const Continued c = restart_and_compare(scene, run, dir.path / "checkpoint.h5", 150, what);
    EXPECT_GE(c.rebuilds, 2u) << what;  // the continuation rebuilds, migrating particles and histories
  }
}

TEST(ExactRestart, GasFluidizedSceneContinuesBitForBit) {
  const scene::Scene scene = read("/tests/reproduce/tiny_fluidization.toml");
  const SharedDir dir("gas");
  for (const bool at_rebuild : {false, true}) {
    DistributedSimulation run = distribute(scene, MPI_COMM_WORLD);
    advance_to(*run.simulation, 8 * static_cast<std::uint64_t>(run.simulation->gas_driver()->dem_steps_per_gas_step()),
               at_rebuild);
    // the pressure solver keeps a hierarchy built for an earlier gas step's coefficients
    const std::vector<double> kept = run.gas->pressure_state();
    ASSERT_GE(kept.size(), 4u);
    EXPECT_EQ(kept[0], 1.0);
    EXPECT_EQ(kept[3], 2.0) << "the matrix holds the hierarchy's coefficients: a fresh solver would do the same";
    const std::string what = at_rebuild ? "gas, checkpoint at a rebuild step" : "gas, checkpoint between rebuilds";
    const Continued c = restart_and_compare(scene, run, dir.path / "checkpoint.h5", 12, what);
    EXPECT_EQ(c.gas_steps, 12u) << what;
    EXPECT_GE(c.rebuilds, 1u) << what;
  }
}

// Without the pressure solver's hierarchy put back, the resumed run's pressure parts from the
// uninterrupted one at the solver's tolerance: what restore_pressure_state is for.
TEST(ExactRestart, AFreshPressureHierarchyWouldDiffer) {
  const scene::Scene scene = read("/tests/reproduce/tiny_fluidization.toml");
  const SharedDir dir("fresh");
  DistributedSimulation run = distribute(scene, MPI_COMM_WORLD);
  for (int k = 0; k < 8; ++k) run.simulation->advance();
  const std::vector<double> kept = run.gas->pressure_state();
  ASSERT_GE(kept.size(), 4u);
  ASSERT_EQ(kept[0], 1.0);  // a hierarchy kept ...
  ASSERT_EQ(kept[1], 0.0);  // ... and not due for a rebuild at the next gas step
  const fs::path file = dir.path / "checkpoint.h5";
  write_run_checkpoint(run, file, kRun, {true, false});
  // the exact state without the pressure solver's: System and gas as resume_exact restores them
  const CheckpointLayout layout = read_checkpoint_layout(MPI_COMM_WORLD, file);
  ASSERT_TRUE(layout.exact);
  const dem::SystemConfig config = simulation::make_system_config(scene);
  auto dec = decompose(scene, MPI_COMM_WORLD, layout.grid, &layout.planes);
  auto halo = std::make_shared<MpiHalo>(dec, config.box);
  ExactPart part = read_exact(*dec, file, *halo);
  dem::System system = dem::System::restore(config, std::move(part.state), halo);
  DistributedSimulation fresh = assemble(scene, dec, halo, std::move(system), simulation::gas_state(part.checkpoint));
  for (int k = 0; k < 3; ++k) {
    run.simulation->advance();
    fresh.simulation->advance();
  }
  const gas::GasState a = run.simulation->gas()->save_state(), b = fresh.simulation->gas()->save_state();
  int differs = same(a.p, b.p) ? 0 : 1, any = 0;
  MPI_Allreduce(&differs, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  EXPECT_EQ(any, 1) << "a fresh hierarchy gave the same pressure";
}

TEST(ExactRestart, ShearedRunContinuesBitForBit) {
  const scene::Scene scene = read("/reproduce/scenes/shear/shear_phi0.3.toml");
  const SharedDir dir("shear");
  for (const bool at_rebuild : {false, true}) {
    DistributedSimulation run = distribute(scene, MPI_COMM_WORLD);
    advance_to(*run.simulation, 50, at_rebuild);
    ASSERT_NE(run.simulation->dem().particles().shear.velocity, 0.0);
    const std::string what = at_rebuild ? "shear, checkpoint at a rebuild step" : "shear, checkpoint between rebuilds";
    const Continued c = restart_and_compare(scene, run, dir.path / "checkpoint.h5", 250, what);
    EXPECT_GE(c.rebuilds, 2u) << what;
  }
}

// The cut planes moved (rebalance, forced), then a checkpoint: the resumed run is made on the
// moved planes the file stores and continues bit for bit. And a checkpoint written with a
// snapshot, right before the balance check: a resume from it makes the same check and move.
// The run starts on uneven z planes (3 gas cells per slab but the last), so that the move
// changes them, and the first resume's planes are not the scene's even ones.
TEST(ExactRestart, AfterMovingTheCutPlanes) {
  const scene::Scene scene = read("/tests/reproduce/tiny_fluidization.toml");
  const SharedDir dir("rebalance");
  const auto even = decompose(scene, MPI_COMM_WORLD);
  Planes start = even->planes();
  const int nz = even->grid()[2];
  const double h = start.at[2].back() / even->cells()[2];
  for (int k = 1; k < nz; ++k) start.at[2][static_cast<std::size_t>(k)] = 3.0 * k * h;
  DistributedSimulation run = distribute(scene, MPI_COMM_WORLD, even->grid(), &start);
  for (int k = 0; k < 10; ++k) run.simulation->advance();
  const fs::path before = dir.path / "before.h5";
  write_run_checkpoint(run, before, kRun, {true, false}, /*snapshot=*/true);
  const Rebalance moved = rebalance(scene, run, before);
  EXPECT_EQ(moved.moved, nz > 1);
  if (nz > 1) {
    EXPECT_GT(moved.before, moved.after);
    EXPECT_NE(run.decomposition->planes().at, start.at);
  }

  // resumed from the snapshot's checkpoint: on the planes it was written on, and the same
  // balance check moves them alike
  std::optional<ExactResume> again = resume_exact(scene, MPI_COMM_WORLD, before);
  ASSERT_TRUE(again.has_value());
  EXPECT_TRUE(again->snapshot);
  EXPECT_EQ(again->parts.decomposition->planes().at, start.at);
  (void)rebalance(scene, again->parts, before);
  expect_same(run, again->parts, "resumed from the snapshot's checkpoint, balanced again");

  for (int k = 0; k < 3; ++k) {
    run.simulation->advance();
    again->parts.simulation->advance();
  }
  const Continued c = restart_and_compare(scene, run, dir.path / "after.h5", 10, "checkpoint after moving the planes");
  EXPECT_EQ(c.gas_steps, 10u);
  for (int k = 0; k < 10; ++k) again->parts.simulation->advance();
  expect_same(run, again->parts, "resumed from the snapshot's checkpoint, 13 advances on");
}

// The file is still the serial layout and the N -> M restart's: io::read_checkpoint reads it
// (and ignores /process_state), another process count resumes through a rebuild.
TEST(ExactRestart, TheCheckpointStillReadsSeriallyAndOnOtherCounts) {
  const scene::Scene scene = read("/tests/reproduce/tiny_fluidization.toml");
  const SharedDir dir("serial");
  DistributedSimulation run = distribute(scene, MPI_COMM_WORLD);
  for (int k = 0; k < 4; ++k) run.simulation->advance();
  const fs::path file = dir.path / "checkpoint.h5";
  write_run_checkpoint(run, file, kRun, {true, false});
  unsigned long mine = run.simulation->dem().particles().n_owned, total = 0;
  MPI_Allreduce(&mine, &total, 1, MPI_UNSIGNED_LONG, MPI_SUM, MPI_COMM_WORLD);
  if (world_rank() == 0) {
    const io::Checkpoint c = io::read_checkpoint(file);
    EXPECT_EQ(c.particles.n_owned, total);
    EXPECT_EQ(c.processes, std::optional<std::uint64_t>(static_cast<std::uint64_t>(world_size())));
    EXPECT_TRUE(c.gas.has_value());
    EXPECT_THROW((void)io::system_state(c), io::IoError);
  }
  const CheckpointLayout layout = read_checkpoint_layout(MPI_COMM_WORLD, file);
  EXPECT_TRUE(layout.exact);
  EXPECT_EQ(layout.grid, run.decomposition->grid());
  EXPECT_EQ(layout.planes.at, run.decomposition->planes().at);
  // on one rank fewer (a 1-rank run at world size 1 reads it on all: the same count)
  if (world_size() > 1) {
    MPI_Comm fewer = MPI_COMM_NULL;
    MPI_Comm_split(MPI_COMM_WORLD, world_rank() < world_size() - 1 ? 0 : MPI_UNDEFINED, 0, &fewer);
    if (fewer != MPI_COMM_NULL) {
      EXPECT_FALSE(resume_exact(scene, fewer, file).has_value());
      const auto dec = decompose(scene, fewer);
      const io::Checkpoint part = read_checkpoint(*dec, file);
      const dem::SystemConfig config = simulation::make_system_config(scene);
      const dem::System sys = restore_system(config, part, std::make_shared<MpiHalo>(dec, config.box));
      unsigned long m = sys.particles().n_owned, all = 0;
      MPI_Allreduce(&m, &all, 1, MPI_UNSIGNED_LONG, MPI_SUM, fewer);
      EXPECT_EQ(all, total);
      EXPECT_EQ(sys.steps(), run.simulation->dem().steps());
      MPI_Comm_free(&fewer);
    }
  }
}

// A halo refuses swap lists that do not fit the particles, and System::restore a state that
// does not fit its neighbour list: the same std::invalid_argument on every rank.
TEST(ExactRestart, ListsThatDoNotFitAreAClearErrorOnEveryRank) {
  const scene::Scene scene = read("/reproduce/scenes/dem/granular_gas_phi0.3.toml");
  const SharedDir dir("bad");
  DistributedSimulation run = distribute(scene, MPI_COMM_WORLD);
  for (int k = 0; k < 5; ++k) run.simulation->advance();
  const fs::path file = dir.path / "checkpoint.h5";
  write_run_checkpoint(run, file, kRun, {true, false});
  const dem::SystemConfig config = simulation::make_system_config(scene);
  const dem::Particles& p = run.simulation->dem().particles();
  dem::Particles owned = p;
  owned.clear_ghosts();

  const auto error_of = [](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  {  // one entry too many received on rank 0
    HaloSwaps bad = run.halo->swaps();
    if (world_rank() == 0) ++bad.swaps.back().recv_count;
    MpiHalo fresh(run.decomposition, config.box);
    dem::Particles q = owned;
    const std::string what = error_of([&] { fresh.restore(bad, q); });
    EXPECT_NE(what.find("MpiHalo::restore: swap 5"), std::string::npos) << what;
    EXPECT_NE(what.find("(process 0)"), std::string::npos) << what;
  }
  {  // an entry sent that did not exist before the swap, on the last rank
    HaloSwaps bad = run.halo->swaps();
    if (world_rank() == world_size() - 1) bad.swaps.front().send.push_back(static_cast<std::uint32_t>(p.size()));
    MpiHalo fresh(run.decomposition, config.box);
    dem::Particles q = owned;
    const std::string what = error_of([&] { fresh.restore(bad, q); });
    EXPECT_NE(what.find("sends entry"), std::string::npos) << what;
  }
  {  // a neighbour list past the entries, on rank 0
    const CheckpointLayout layout = read_checkpoint_layout(MPI_COMM_WORLD, file);
    auto dec = decompose(scene, MPI_COMM_WORLD, layout.grid, &layout.planes);
    auto halo = std::make_shared<MpiHalo>(dec, config.box);
    ExactPart part = read_exact(*dec, file, *halo);
    if (world_rank() == 0 && !part.state.nl_partner.empty())
      part.state.nl_partner.back() = static_cast<std::uint32_t>(part.state.particles.size());
    const std::string what = error_of([&] { (void)dem::System::restore(config, std::move(part.state), halo); });
    EXPECT_NE(what.find("System::restore:"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace cgcm::parallel
