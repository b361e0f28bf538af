#include "solver/parallel/distributed_simulation.hpp"

#include <algorithm>
#include <vector>

#include "solver/parallel/initial_state.hpp"
#include "solver/parallel/load_balance.hpp"
#include "solver/parallel/parallel_io.hpp"
#include "solver/scene/scene_reader.hpp"
#include "solver/simulation/gas_checkpoint.hpp"
#include "solver/simulation/system_builder.hpp"

namespace cgcm::parallel {

namespace {
std::array<int, 3> cells_of(const scene::Scene& scene) {
  return scene.effects.gas ? scene::gas_cells(scene) : std::array<int, 3>{0, 0, 0};
}
}  // namespace

std::shared_ptr<const Decomposition> decompose(const scene::Scene& scene, MPI_Comm comm, std::array<int, 3> grid,
                                              const Planes* planes) {
  const dem::SystemConfig config = simulation::make_system_config(scene);
  return std::make_shared<const Decomposition>(comm, config.box.length, grid, cells_of(scene), planes,
                                               /*sheared=*/config.box.shear_rate != 0.0);
}

DistributedSimulation distribute(const scene::Scene& scene, MPI_Comm comm, std::array<int, 3> grid, const Planes* planes) {
  auto dec = decompose(scene, comm, grid, planes);
  dem::Particles mine = initial_particles(scene, *dec);
  return distribute(scene, std::move(dec), std::move(mine), std::nullopt);
}

DistributedSimulation distribute(const scene::Scene& scene, std::shared_ptr<const Decomposition> dec, dem::Particles owned,
                                 std::optional<gas::GasState> gas_state) {
  const dem::SystemConfig config = simulation::make_system_config(scene);
  auto halo = std::make_shared<MpiHalo>(dec, config.box);
  keep_owned(owned, *dec, config.box);
  dem::System system(config, std::move(owned), halo);
  return assemble(scene, std::move(dec), std::move(halo), std::move(system), std::move(gas_state));
}

DistributedSimulation assemble(const scene::Scene& scene, std::shared_ptr<const Decomposition> dec,
                               std::shared_ptr<MpiHalo> halo, dem::System system, std::optional<gas::GasState> gas_state) {
  DistributedSimulation d;
  d.decomposition = std::move(dec);
  d.halo = std::move(halo);
  if (scene.effects.gas) d.gas = std::make_shared<const GasDistribution>(*d.decomposition);
  d.simulation = std::make_unique<simulation::Simulation>(scene, std::move(system), std::move(gas_state), d.gas);
  return d;
}

void write_run_checkpoint(const DistributedSimulation& parts, const std::filesystem::path& file, const io::RunInfo& run,
                          const io::WriteOptions& options, bool snapshot) {
  const simulation::Simulation& sim = *parts.simulation;
  std::optional<io::Checkpoint::Gas> gas;
  if (const auto* g = sim.gas()) gas = simulation::gas_checkpoint(g->save_state());
  const io::CheckpointData data = io::checkpoint_data(sim.dem(), run, gas ? &*gas : nullptr);
  ProcessState exact = process_state(sim.dem(), *parts.halo);
  if (parts.gas) exact.pressure = parts.gas->pressure_state();
  exact.snapshot = snapshot;
  write_checkpoint(*parts.decomposition, file, data, options, &exact);
}

std::optional<ExactResume> resume_exact(const scene::Scene& scene, MPI_Comm comm, const std::filesystem::path& file) {
  const CheckpointLayout layout = read_checkpoint_layout(comm, file);
  int size = 1;
  MPI_Comm_size(comm, &size);
  if (!layout.exact || layout.processes != static_cast<std::uint64_t>(size)) return std::nullopt;
  const dem::SystemConfig config = simulation::make_system_config(scene);
  auto dec = decompose(scene, comm, layout.grid, &layout.planes);
  auto halo = std::make_shared<MpiHalo>(dec, config.box);
  ExactPart part = read_exact(*dec, file, *halo);
  dem::System system = dem::System::restore(config, std::move(part.state), halo);
  ExactResume r;
  r.snapshot = part.snapshot;
  r.parts = assemble(scene, std::move(dec), std::move(halo), std::move(system), simulation::gas_state(part.checkpoint));
  if (r.parts.gas) r.parts.gas->restore_pressure_state(part.pressure);
  return r;
}

namespace {
// Largest over the mean of per-process counts summed over comm (counts indexed by rank).
double max_over_mean(std::vector<long> counts, MPI_Comm comm) {
  std::vector<long> all(counts.size());
  MPI_Allreduce(counts.data(), all.data(), static_cast<int>(counts.size()), MPI_LONG, MPI_SUM, comm);
  long mx = 0, sum = 0;
  for (long c : all) {
    mx = std::max(mx, c);
    sum += c;
  }
  return sum > 0 ? static_cast<double>(mx) * static_cast<double>(all.size()) / static_cast<double>(sum) : 1.0;
}
}  // namespace

Rebalance rebalance(const scene::Scene& scene, DistributedSimulation& parts, const std::filesystem::path& checkpoint,
                    double threshold, double min_gain) {
  const Decomposition& dec = *parts.decomposition;
  const MPI_Comm comm = dec.comm();
  const dem::System& sys = parts.simulation->dem();
  const dem::Particles& p = sys.particles();
  const std::size_t ranks = static_cast<std::size_t>(dec.size());
  Rebalance r;
  std::vector<long> mine(ranks, 0);
  mine[static_cast<std::size_t>(dec.rank())] = static_cast<long>(p.n_owned);
  r.before = r.after = max_over_mean(mine, comm);
  const auto& grid = dec.grid();
  r.axis = grid[2] >= grid[1] && grid[2] >= grid[0] ? 2 : (grid[1] >= grid[0] ? 1 : 0);
  if (r.before <= threshold || grid[static_cast<std::size_t>(r.axis)] < 2) return r;

  // the layer counts of every process summed, and the balanced planes every process computes alike
  std::vector<Vec3> x(p.x.begin(), p.x.begin() + static_cast<long>(p.n_owned));
  for (Vec3& xi : x) xi = sys.box().wrap(xi);
  const std::vector<long> local = layer_counts(dec.planes(), dec.box(), dec.cells(), r.axis, x);
  std::vector<long> counts(local.size());
  MPI_Allreduce(local.data(), counts.data(), static_cast<int>(local.size()), MPI_LONG, MPI_SUM, comm);
  double r_max = 0.0, r_all = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) r_max = std::max(r_max, p.radius[i]);
  MPI_Allreduce(&r_max, &r_all, 1, MPI_DOUBLE, MPI_MAX, comm);
  const Planes planes = balanced_planes(dec.planes(), dec.box(), dec.cells(), r.axis, std::span<const long>(counts),
                                        dem::System::ghost_range(sys.config(), r_all));
  // the load the new planes give, exactly
  std::vector<long> next(ranks, 0);
  const Load l = load(planes, x);
  for (std::size_t k = 0; k < ranks && k < l.counts.size(); ++k) next[k] = l.counts[k];
  const double after = max_over_mean(next, comm);
  if (after * min_gain > r.before) return r;

  // continue from the checkpoint on the new planes
  auto new_dec = std::make_shared<const Decomposition>(comm, dec.box(), grid, dec.cells(), &planes,
                                                       /*sheared=*/sys.config().box.shear_rate != 0.0);
  const io::Checkpoint part = read_checkpoint(*new_dec, checkpoint);
  const dem::SystemConfig config = simulation::make_system_config(scene);
  auto halo = std::make_shared<MpiHalo>(new_dec, config.box);
  dem::System system = restore_system(config, part, halo);
  std::shared_ptr<const GasDistribution> gas;
  if (scene.effects.gas) gas = std::make_shared<const GasDistribution>(*new_dec);
  parts.simulation->replace(scene, std::move(system), simulation::gas_state(part), gas);
  parts.gas = std::move(gas);  // the old distribution goes before the decomposition it refers to
  parts.halo = std::move(halo);
  parts.decomposition = std::move(new_dec);
  r.moved = true;
  r.after = after;
  return r;
}

}  // namespace cgcm::parallel
