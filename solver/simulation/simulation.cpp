#include "solver/simulation/simulation.hpp"

#include <fmt/format.h>

#include <cmath>

#include "solver/scene/scene_error.hpp"
#include "solver/scene/scene_reader.hpp"
#include "solver/simulation/system_builder.hpp"

namespace cgcm::simulation {

using scene::DragLawName;
using scene::Scene;

Simulation::Simulation(const Scene& scene) : dem_(std::make_unique<dem::System>(build_system(scene))) {
  if (scene.effects.gas) couple_gas(scene);
}

Simulation::Simulation(const Scene& scene, dem::System restored, std::optional<gas::GasState> gas_state,
                       std::shared_ptr<const gas::Distribution> dist)
    : dist_(std::move(dist)), dem_(std::make_unique<dem::System>(std::move(restored))) {
  if (!scene.effects.gas) return;
  couple_gas(scene);  // maps the particles into a fresh gas ...
  if (gas_state) gas_->restore(std::move(*gas_state));  // ... then puts the saved gas back, bit for bit
}

void Simulation::replace(const Scene& scene, dem::System dem, std::optional<gas::GasState> gas_state,
                         std::shared_ptr<const gas::Distribution> dist) {
  const coupling::CouplingCost cost = driver_ ? driver_->cost() : coupling::CouplingCost{};
  driver_.reset();
  coupling_.reset();
  gas_.reset();
  dist_ = std::move(dist);
  dem_ = std::make_unique<dem::System>(std::move(dem));
  if (!scene.effects.gas) return;
  couple_gas(scene);
  if (gas_state) gas_->restore(std::move(*gas_state));
  driver_->add_cost(cost);
}

void Simulation::couple_gas(const Scene& scene) {
  // parse_scene checked (gas_cells) that the cells tile the box and that the coupling supports the scene
  const auto n = scene::gas_cells(scene);
  const gas::Grid grid(n[0], n[1], n[2], scene.gas.cell_size);
  gas::GasParams gp;
  gp.gas = {scene.gas.rho_g, scene.gas.mu_g};
  const auto& g = dem_->config().gravity;
  gp.gravity = {g.x, g.y, g.z};
  gas_ = std::make_unique<gas::GasSolver>(grid, gp, dist_);
  coupling::CouplingParams cp;
  cp.drag.model = scene.gas.drag == DragLawName::wen_yu ? physics::DragModel::wen_yu : physics::DragModel::beetstra;
  coupling_ = std::make_unique<coupling::TwoWayCoupling>(grid, cp, dist_);
  driver_ = std::make_unique<coupling::CfdDemStep>(*dem_, *gas_, *coupling_, scene.gas.dem_steps_per_gas_step);
}

void Simulation::advance(std::vector<dem::PairForce>* record) {
  if (driver_) {
    driver_->step(record);
  } else if (record != nullptr) {
    dem_->step_and_record(*record);
  } else {
    dem_->step();
  }
}

void Simulation::advance_many(std::size_t n) {
  if (driver_) {
    for (std::size_t k = 0; k < n; ++k) driver_->step(nullptr);
  } else {
    dem_->run(n);  // equal particles: the half kicks of consecutive steps fused, bit for bit
  }
}

double Simulation::advance_time() const noexcept { return driver_ ? driver_->gas_dt() : dem_->dt(); }

Simulation::GasOutput Simulation::gas_output() const {
  GasOutput out;
  if (!gas_) return out;
  const gas::CellLayout& l = gas_->layout();
  for (std::size_t d = 0; d < 3; ++d) {
    out.n[d] = static_cast<std::size_t>(l.cells()[d]);
    out.first[d] = static_cast<std::size_t>(l.first_cell()[d]);
  }
  out.h = gas_->grid().h();
  out.phi = l.pack(coupling_->solid_fraction());
  out.p_g = l.pack(gas_->pressure());
  out.u_g.reserve(3 * l.owned());
  const auto& u = gas_->velocity();
  l.for_owned([&](std::size_t c) {
    for (int d = 0; d < 3; ++d)  // centre value: mean of the lower and upper d-faces
      out.u_g.push_back(0.5 * (u[static_cast<std::size_t>(d)][c] + u[static_cast<std::size_t>(d)][l.upper(c, d)]));
  });
  return out;
}

}  // namespace cgcm::simulation
