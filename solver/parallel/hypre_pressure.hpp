#pragma once
// The periodic variable-coefficient pressure equation of the projection step,
//     L p = -div( c grad p ) = b   (7-point MAC discretisation, gas/pressure_solver.hpp),
// solved over a domain decomposition (issue 15) with hypre's Struct interface: every rank
// holds its block of gas cells (Decomposition::cell_range), hypre's grid is periodic with
// the global extents, the matrix is stored symmetric, and the method is CG preconditioned
// by one PFMG V-cycle (geometric multigrid, so the iteration count stays flat under
// refinement as it does for the serial FFT preconditioner, but with only nearest-neighbour
// communication).
//
// Same contract as gas::PressureSolver: b's mean is removed first (the periodic problem is
// solvable only for zero-mean b), p is the initial guess on entry and the zero-mean
// solution on return, and the stopping rule is ||b - L p||_2 <= max(rtol ||b||_2, atol)
// with Euclidean norms over all cells of all ranks.
//
// Tolerance mapping: with SetTwoNorm(1) hypre's PCG stops when <r,r> < max(rtol^2 <b,b>,
// atol^2) (krylov/pcg.c), i.e. the serial rule, but on its recursively updated residual.
// The solver therefore recomputes the true residual b - L p after the solve and, where
// round-off left it above the target, restarts PCG from the current p; stats.residual is
// always the true one.
//
// Singular operator: L's null space is the constants. With b of zero mean, b is in L's
// range, CG on the semi-definite system converges, and any constant the preconditioner
// adds to p is removed by the final zero-mean projection. PFMG coarsens the periodic grid
// down to a coarsest level whose Galerkin operator has a zero diagonal; hypre detects
// that (hypre_StructMatrixZeroDiagonal in pfmg_setup.c) and skips relaxation there, so no
// shift or pinning of the operator is needed and the solution is that of the unmodified L.
#include <HYPRE_struct_ls.h>

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "solver/gas/grid.hpp"
#include "solver/gas/pressure_solver.hpp"
#include "solver/parallel/decomposition.hpp"

namespace cgcm::parallel {

// This rank's block of the global gas grid: global cells lo[d] .. lo[d] + n[d] - 1 along
// each axis d. Local fields (scalars and the face field, c[d] on the lower d-face of each
// local cell) are stored x-fastest over the block: index(i, j, k) = i + n_x (j + n_y k) with
// local i, j, k in [0, n).
struct LocalBlock {
  std::array<int, 3> lo{0, 0, 0}, n{0, 0, 0};

  [[nodiscard]] static LocalBlock of(const Decomposition& dec) noexcept;
  [[nodiscard]] std::size_t cells() const noexcept {
    return static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(n[2]);
  }
  [[nodiscard]] std::size_t index(int i, int j, int k) const noexcept {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(n[0]) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(k));
  }
  // Whether global cell (i, j, k) lies in the block.
  [[nodiscard]] bool contains(int i, int j, int k) const noexcept {
    return i >= lo[0] && i < lo[0] + n[0] && j >= lo[1] && j < lo[1] + n[1] && k >= lo[2] && k < lo[2] + n[2];
  }
  // This block's cells of a field over the whole grid (x-fastest), in the block's own order.
  [[nodiscard]] std::vector<double> extract(const gas::Grid& global, std::span<const double> field) const {
    std::vector<double> out(cells());
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) out[index(i, j, k)] = field[global.index(lo[0] + i, lo[1] + j, lo[2] + k)];
    return out;
  }
  [[nodiscard]] gas::FaceField extract(const gas::Grid& global, const gas::FaceField& field) const {
    return {extract(global, field[0]), extract(global, field[1]), extract(global, field[2])};
  }
};

// Wall-clock seconds of the last solve() or apply(), maximum over ranks.
struct HypreTiming {
  double setup = 0.0;  // face halo + matrix assembly + PCG/PFMG setup (0 when c was unchanged)
  double solve = 0.0;  // PCG iterations + true-residual checks + zero-mean projection
};

class HyprePressureSolver {
 public:
  // dec must carry global_grid's cells (dec.cells() == global_grid.dims()), else
  // std::invalid_argument. dec must outlive the solver.
  HyprePressureSolver(const Decomposition& dec, const gas::Grid& global_grid, gas::PressureSolverParams params = {});
  ~HyprePressureSolver();
  HyprePressureSolver(const HyprePressureSolver&) = delete;
  HyprePressureSolver& operator=(const HyprePressureSolver&) = delete;

  // Collective over dec.comm(). c_local, b_local and p_local are this rank's block
  // (LocalBlock index). Throws std::invalid_argument on every rank when any rank passes a
  // field of the wrong size or a face coefficient that is not > 0, and std::runtime_error
  // on every rank when max_iterations is reached. The matrix and the PFMG hierarchy are
  // kept while c is unchanged (bitwise on every rank), so repeated solves with new b skip
  // the setup; a new c reuses the PFMG hierarchy of an earlier one while it serves.
  gas::PressureSolveStats solve(const gas::FaceField& c_local, std::span<const double> b_local,
                                std::span<double> p_local);

  // y = L x on this rank's block (collective; the same checks as solve).
  void apply(const gas::FaceField& c_local, std::span<const double> x_local, std::span<double> y_local);

  [[nodiscard]] const LocalBlock& block() const noexcept { return block_; }
  [[nodiscard]] const HypreTiming& last_timing() const noexcept { return timing_; }
  // How many times the matrix was assembled (once per distinct c), and how many PFMG
  // hierarchies were built (the first c, then whenever a kept hierarchy's solves needed
  // half again as many iterations as its first: see assemble()).
  [[nodiscard]] int setups() const noexcept { return setups_; }
  [[nodiscard]] int hierarchies() const noexcept { return hierarchies_; }
  [[nodiscard]] const gas::PressureSolverParams& params() const noexcept { return params_; }
  void set_params(const gas::PressureSolverParams& p) noexcept { params_ = p; }

  // What the solver keeps from one solve to the next that changes later solutions: the PFMG
  // hierarchy (built for the coefficients of an earlier solve, and kept while it serves), the
  // coefficients the matrix holds, and the rebuild rule's iteration count and flag. A fresh
  // solver would precondition the next solve with a hierarchy of its coefficients, so a run
  // resumed from a checkpoint puts this back to solve as the writing run does, bit for bit.
  // Flat doubles of this rank: [hierarchy kept (0/1), rebuild due (0/1), iterations of the
  // hierarchy's first solve (-1: none yet), matrix (0: none, 1: the hierarchy's
  // coefficients, 2: its own, stored)], then the hierarchy's coefficients (3 n_block, face
  // component d at d n_block + c, the block's order) when kept, then the matrix's when its own.
  [[nodiscard]] std::vector<double> saved_state() const;
  // Collective: puts a saved_state() of a solver on the same block back (the hierarchy rebuilt
  // for its coefficients, then the matrix set to its own). std::invalid_argument on every
  // rank when a rank's state does not fit its block.
  void restore_state(std::span<const double> saved);

 private:
  void validate(const gas::FaceField& c, std::span<const double> x, std::span<const double> y) const;
  // Assembles L for c when c differs from the cached coefficients on some rank; returns
  // whether it did. Collective.
  bool assemble(const gas::FaceField& c);
  void setup_solver();
  void judge_hierarchy(int iterations);
  void destroy_solver() noexcept;
  // Global sum over the ranks.
  [[nodiscard]] double sum(double local) const;
  // y = L x with hypre's matrix (x is copied into x_, the result read from y_).
  void matvec(std::span<const double> x, std::span<double> y);

  const Decomposition* dec_;
  gas::PressureSolverParams params_;
  LocalBlock block_;
  double inv_h2_;
  std::size_t global_cells_;
  std::array<HYPRE_Int, 3> ilower_{}, iupper_{};

  HYPRE_StructGrid grid_ = nullptr;
  HYPRE_StructStencil stencil_ = nullptr;
  HYPRE_StructMatrix A_ = nullptr;
  HYPRE_StructVector b_ = nullptr, x_ = nullptr, y_ = nullptr;
  HYPRE_StructSolver pcg_ = nullptr, pfmg_ = nullptr;

  gas::FaceField c_cached_;     // the coefficients A_ holds (empty: none yet)
  gas::FaceField c_hierarchy_;  // those the PFMG hierarchy was built for (with solver_ready_)
  bool solver_ready_ = false;
  bool refresh_ = false;       // rebuild the hierarchy at the next new c
  int fresh_iterations_ = -1;  // iterations of the hierarchy's first solve (-1: none yet)
  int setups_ = 0, hierarchies_ = 0;
  HypreTiming timing_;
};

}  // namespace cgcm::parallel
