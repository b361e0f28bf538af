#pragma once
// How the gas grid is shared out over processes (issue 15): what a GasSolver and a
// TwoWayCoupling need from a domain decomposition, behind an interface so that the gas
// library does not depend on MPI (the implementation is parallel::GasDistribution).
// A null Distribution everywhere means one process holding the whole periodic grid.
//
//   block()          this process's cells (CellLayout's block: lo, n per axis);
//   lattice_halo(g)  the two halo operations on a lattice over the block padded by g layers
//                    on every side (x fastest, `components` values per cell interleaved):
//                    fill_ghosts (forward: every ghost takes the value of the cell it stands
//                    for) and sum_into_owners (reverse: ghost values are added to the cells
//                    they stand for, then zeroed); AMReX's FillBoundary and SumBoundary;
//   sum, max         reductions over every process (collective);
//   pressure_solver  the distributed solve of the projection's pressure equation on fields
//                    in the block layout (CellLayout with one ghost layer).
#include <array>
#include <memory>
#include <span>

#include "solver/gas/cell_layout.hpp"
#include "solver/gas/pressure_solver.hpp"

namespace cgcm::gas {

class LatticeHalo {
 public:
  virtual ~LatticeHalo() = default;
  virtual void fill_ghosts(std::span<double> padded, int components) = 0;
  virtual void sum_into_owners(std::span<double> padded, int components) = 0;
};

class Distribution {
 public:
  virtual ~Distribution() = default;
  [[nodiscard]] virtual std::array<int, 3> block_first_cell() const = 0;
  [[nodiscard]] virtual std::array<int, 3> block_cells() const = 0;
  [[nodiscard]] virtual std::unique_ptr<LatticeHalo> lattice_halo(int layers) const = 0;
  [[nodiscard]] virtual double sum(double local) const = 0;
  [[nodiscard]] virtual double max(double local) const = 0;
  [[nodiscard]] virtual std::unique_ptr<PressureSolve> pressure_solver(const Grid& grid, const CellLayout& layout,
                                                                       PressureSolverParams params) const = 0;
  // The layout of this process's cells.
  [[nodiscard]] CellLayout layout(const Grid& grid) const { return CellLayout(grid, block_first_cell(), block_cells()); }
};

}  // namespace cgcm::gas
