#pragma once
// gas::Distribution over a Decomposition (issue 15): the process's block of gas cells
// (Decomposition::cell_range), CellHalo for the ghost layers of any padded block lattice,
// MPI_Allreduce for the global sums and maxima, and the hypre pressure solver on the block
// (the GasSolver's fields are packed to hypre's unpadded block order and back).
#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <vector>

#include "solver/gas/distribution.hpp"
#include "solver/parallel/cell_halo.hpp"
#include "solver/parallel/decomposition.hpp"

namespace cgcm::parallel {

class HyprePressureSolver;

class GasDistribution final : public gas::Distribution {
 public:
  // dec must carry the gas grid's cells and outlive every user of this distribution.
  explicit GasDistribution(const Decomposition& dec);

  [[nodiscard]] std::array<int, 3> block_first_cell() const override;
  [[nodiscard]] std::array<int, 3> block_cells() const override;
  // CellHalo with `layers` ghost layers on every side (blocks must be at least that thick).
  [[nodiscard]] std::unique_ptr<gas::LatticeHalo> lattice_halo(int layers) const override;
  [[nodiscard]] double sum(double local) const override;
  [[nodiscard]] double max(double local) const override;
  [[nodiscard]] std::unique_ptr<gas::PressureSolve> pressure_solver(const gas::Grid& grid, const gas::CellLayout& layout,
                                                                    gas::PressureSolverParams params) const override;
  [[nodiscard]] const Decomposition& decomposition() const noexcept { return *dec_; }

  // Traffic counters (inputs of bench/mpi/coupled_model.py), cumulative since construction:
  // the halo operations of every lattice_halo(layers) made here, summed per layer count
  // (zero for a count never made), and the sum / max reductions (one MPI_Allreduce each).
  // The pressure solver's own traffic (hypre) is not in them.
  [[nodiscard]] CellHaloTraffic cell_traffic(int layers) const;
  [[nodiscard]] std::uint64_t reductions() const noexcept { return *reductions_; }

  // The kept state of the pressure solver made last here (HyprePressureSolver::saved_state:
  // its PFMG hierarchy and rebuild rule), for a checkpoint a same-N resume continues from bit
  // for bit; empty while it lives on no solver. restore_pressure_state puts a saved one back
  // into that solver (collective); std::logic_error when none lives.
  [[nodiscard]] std::vector<double> pressure_state() const;
  void restore_pressure_state(std::span<const double> saved) const;

 private:
  const Decomposition* dec_;
  std::shared_ptr<std::map<int, std::shared_ptr<CellHaloTraffic>>> traffic_ =
      std::make_shared<std::map<int, std::shared_ptr<CellHaloTraffic>>>();
  std::shared_ptr<std::uint64_t> reductions_ = std::make_shared<std::uint64_t>(0);
  // the solver pressure_solver() made last, while it lives (it clears this when destroyed)
  std::shared_ptr<HyprePressureSolver*> pressure_ = std::make_shared<HyprePressureSolver*>(nullptr);
};

}  // namespace cgcm::parallel
