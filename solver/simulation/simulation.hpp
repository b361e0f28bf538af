#pragma once
// A scene's simulation: the DEM system and, when the scene couples a gas, the gas solver
// with the two-way coupling (solver/gas). advance() moves it by one unit: one DEM step,
// or one coupling interval (gas step + dem_steps_per_gas_step DEM steps).

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "solver/dem/system.hpp"
#include "solver/coupling/two_way_coupling.hpp"
#include "solver/coupling/cfd_dem_step.hpp"
#include "solver/gas/gas_solver.hpp"
#include "solver/scene/scene.hpp"

namespace cgcm::simulation {

class Simulation {
 public:
  // Throws SceneError for a scene that cannot be built (impossible insertion, a box that
  // is not a whole number of gas cells, ...), before anything is written anywhere.
  explicit Simulation(const scene::Scene& scene);
  // From a given DEM system (restored from a checkpoint, or built from another run's
  // particles) and, for a gas-coupled scene, a saved gas state put back bit for bit, or
  // (nullopt) a fresh gas mapped from the particles. With a Distribution (domain
  // decomposition, gas/distribution.hpp) the gas holds this process's block and `dem` must
  // run with the matching halo (parallel::distribute builds both); every call is then
  // collective.
  Simulation(const scene::Scene& scene, dem::System dem, std::optional<gas::GasState> gas_state,
             std::shared_ptr<const gas::Distribution> dist = nullptr);

  // The same simulation continued from another split of it (a decomposed run after moving its
  // cut planes: parallel::rebalance): the given DEM system, gas block and Distribution replace
  // the current ones; the coupled step's accumulated cost carries over.
  void replace(const scene::Scene& scene, dem::System dem, std::optional<gas::GasState> gas_state,
               std::shared_ptr<const gas::Distribution> dist);

  // One unit of time advance(); with `record`, its last DEM step records the pair forces.
  void advance(std::vector<dem::PairForce>* record = nullptr);
  // n of them without recording, bit for bit n advance() calls.
  void advance_many(std::size_t n);
  // Simulated time one advance() covers [s], and its DEM steps.
  [[nodiscard]] double advance_time() const noexcept;
  [[nodiscard]] std::uint64_t steps_per_advance() const noexcept {
    return driver_ ? static_cast<std::uint64_t>(driver_->dem_steps_per_gas_step()) : 1;
  }

  [[nodiscard]] dem::System& dem() noexcept { return *dem_; }
  [[nodiscard]] const dem::System& dem() const noexcept { return *dem_; }
  [[nodiscard]] bool has_gas() const noexcept { return gas_ != nullptr; }
  [[nodiscard]] const gas::GasSolver* gas() const noexcept { return gas_.get(); }
  [[nodiscard]] const coupling::TwoWayCoupling* coupling() const noexcept { return coupling_.get(); }
  [[nodiscard]] const coupling::CfdDemStep* gas_driver() const noexcept { return driver_.get(); }

  // Cell-centred gas fields for output: phi (from the last mapping), u_g (face values
  // averaged to centres), p_g'' (periodic part); x-fastest over this process's cells (the
  // whole grid, or its block: n cells from global cell `first`).
  struct GasOutput {
    std::array<std::size_t, 3> n{}, first{};
    double h = 0.0;
    std::vector<double> phi, u_g, p_g;
  };
  [[nodiscard]] GasOutput gas_output() const;

 private:
  void couple_gas(const scene::Scene& scene);

  std::shared_ptr<const gas::Distribution> dist_;
  std::unique_ptr<dem::System> dem_;
  std::unique_ptr<gas::GasSolver> gas_;
  std::unique_ptr<coupling::TwoWayCoupling> coupling_;
  std::unique_ptr<coupling::CfdDemStep> driver_;
};

}  // namespace cgcm::simulation
