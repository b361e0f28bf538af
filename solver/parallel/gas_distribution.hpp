#pragma once
// gas::Distribution over a Decomposition (issue 15): the process's block of gas cells
// (Decomposition::cell_range), CellHalo for the ghost layers of any padded block lattice,
// MPI_Allreduce for the global sums and maxima, and the hypre pressure solver on the block
// (the GasSolver's fields are packed to hypre's unpadded block order and back).
#include <memory>

#include "solver/gas/distribution.hpp"
#include "solver/parallel/decomposition.hpp"

namespace cgcm::parallel {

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

 private:
  const Decomposition* dec_;
};

}  // namespace cgcm::parallel
