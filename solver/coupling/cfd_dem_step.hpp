#pragma once
// The CFD-DEM step: the one place where the coupling meets the DEM (cgcm::dem).
//
// One coupling interval (= one gas step, dt_gas = n_sub * dt_dem):
//   1. view the owned particles (x, v, r, m) as a ParticleView (spans, no copy);
//   2. TwoWayCoupling::step: map phi and the drag, advance the gas by dt_gas, and
//      interpolate f_{g->p,i} = -V_p grad p_g + f_d,i (two_way_coupling.hpp);
//   3. hand f_{g->p,i} to the DEM as its external forces (System::set_external_forces:
//      the first velocity-Verlet half-kick already uses them);
//   4. run n_sub DEM steps with that force held constant.
// The DEM applies m g itself (SystemConfig::gravity); it must equal GasParams::gravity.
// Total momentum (gas + particles) is conserved to round-off across intervals: the
// impulse f dt_gas the particles receive in 4 is the one the gas gave up in 2.
#include <chrono>
#include <cstddef>
#include <vector>

#include "solver/coupling/defaults.hpp"  // kDefaultDemStepsPerGasStep
#include "solver/dem/system.hpp"
#include "solver/coupling/two_way_coupling.hpp"
#include "solver/gas/gas_solver.hpp"

namespace cgcm::coupling {

// Wall seconds spent in each part of the coupled step, accumulated.
struct CouplingCost {
  double dem = 0.0;          // n_sub DEM steps
  double mapping = 0.0;      // particle -> grid (phi, K, S)
  double gas = 0.0;          // gas step incl. pressure solve
  double interpolation = 0.0;  // grid -> particle forces
  std::size_t pressure_iterations = 0;
  std::size_t gas_steps = 0;
};

class CfdDemStep {
 public:
  // dem_steps_per_gas_step >= 1 (the coupling interval). Maps the initial particle state
  // into the gas (eps without a continuity source). Throws std::invalid_argument when the
  // box, grid or gravity of the two sides disagree.
  CfdDemStep(dem::System& dem, GasSolver& gas, TwoWayCoupling& coupling,
                 int dem_steps_per_gas_step = kDefaultDemStepsPerGasStep);

  // One coupling interval (steps 1-4 above). Throws std::runtime_error when the gas's
  // convective CFL number |u| dt_gas / h exceeds max_cfl() after the gas step (the explicit
  // convection would go unstable): shorten the coupling interval.
  // With `record_last`, the interval's last DEM step records its pair forces (snapshots).
  GasStepStats step(std::vector<dem::PairForce>* record_last = nullptr);
  void set_max_cfl(double c) noexcept { max_cfl_ = c; }
  [[nodiscard]] double max_cfl() const noexcept { return max_cfl_; }
  void run(std::size_t n_intervals) { for (std::size_t s = 0; s < n_intervals; ++s) step(); }

  [[nodiscard]] double gas_dt() const noexcept { return dem_->dt() * n_sub_; }
  [[nodiscard]] int dem_steps_per_gas_step() const noexcept { return n_sub_; }
  [[nodiscard]] const CouplingCost& cost() const noexcept { return cost_; }
  // Adds the cost of an earlier step object of the same run (simulation::Simulation::replace).
  void add_cost(const CouplingCost& c) noexcept {
    cost_.dem += c.dem;
    cost_.mapping += c.mapping;
    cost_.gas += c.gas;
    cost_.interpolation += c.interpolation;
    cost_.pressure_iterations += c.pressure_iterations;
    cost_.gas_steps += c.gas_steps;
  }
  // Total momentum of the gas and the particles [kg m/s] (whole domain; collective on a block).
  [[nodiscard]] Vec3 total_momentum() const;

 private:
  [[nodiscard]] ParticleView view() const;

  dem::System* dem_;
  GasSolver* gas_;
  TwoWayCoupling* coupling_;
  int n_sub_;
  double max_cfl_ = 1.0;
  std::vector<Vec3> f_;  // f_{g->p,i} of the current interval
  CouplingCost cost_;
};

}  // namespace cgcm::coupling
