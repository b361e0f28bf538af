#include "solver/parallel/distributed_simulation.hpp"

#include "solver/scene/scene_reader.hpp"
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
  return std::make_shared<const Decomposition>(comm, config.box.length, grid, cells_of(scene), planes);
}

DistributedSimulation distribute(const scene::Scene& scene, MPI_Comm comm, std::array<int, 3> grid, const Planes* planes) {
  dem::System initial = simulation::build_system(scene);
  return distribute(scene, decompose(scene, comm, grid, planes), initial.particles(), std::nullopt);  // keep_owned drops its ghosts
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

}  // namespace cgcm::parallel
