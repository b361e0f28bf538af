#pragma once
// Variable-coefficient periodic pressure equation of the projection step (gas_solver.hpp):
//     L p = -div( c grad p ) = b,    c > 0 on the faces, b of zero mean,
// discretised on the MAC grid (7-point, second order). L is symmetric positive
// semi-definite with the constants as its null space; the solution is the one of zero mean.
//
// Method: preconditioned conjugate gradients. The preconditioner is the exact inverse of
// the constant-coefficient periodic operator  -c_mean lap_h  applied by FFT (FFTW r2c/c2r,
// eigenvalues sum_d (2 - 2 cos(2 pi k_d / n_d)) / h^2). Its condition number for L is
// bounded by max(c)/min(c), independent of the number of cells, so the iteration count
// stays flat under refinement and the cost per solve grows like N log N (two FFTs and one
// stencil sweep per iteration).
// Stopping rule: ||b - L p||_2 <= max(rtol ||b||_2, atol) (Euclidean norms over cells).
#include <cstddef>
#include <memory>
#include <span>

#include "solver/gas/grid.hpp"

namespace cgcm::gas {

struct PressureSolverParams {
  double rtol = 1e-8;        // relative residual target
  double atol = 0.0;         // absolute residual floor [units of b]
  int max_iterations = 500;  // a solve that does not converge throws
};

struct PressureSolveStats {
  int iterations = 0;
  double residual = 0.0;          // final ||b - L p||_2
  double initial_residual = 0.0;  // ||b - L p0||_2 (warm start)
  double rhs_norm = 0.0;          // ||b||_2
};

// The one step of the projection a GasSolver calls: the serial PressureSolver below, or a
// distributed one on a block of the grid (distribution.hpp). Fields in the caller's layout.
class PressureSolve {
 public:
  virtual ~PressureSolve() = default;
  virtual PressureSolveStats solve(const FaceField& c, std::span<const double> b, std::span<double> p) = 0;
  virtual void set_params(const PressureSolverParams& p) = 0;
};

class PressureSolver final : public PressureSolve {
 public:
  PressureSolver(const Grid& grid, PressureSolverParams params = {});
  ~PressureSolver();
  PressureSolver(const PressureSolver&) = delete;
  PressureSolver& operator=(const PressureSolver&) = delete;
  PressureSolver(PressureSolver&&) noexcept;
  PressureSolver& operator=(PressureSolver&&) noexcept;

  // Solve L p = b with face coefficients c (c[d] on the lower d-faces). p is the initial
  // guess on entry (warm start) and the zero-mean solution on return. b is used after
  // its mean is removed (the periodic problem is solvable only for zero-mean b).
  // Throws std::runtime_error if max_iterations is reached.
  PressureSolveStats solve(const FaceField& c, std::span<const double> b, std::span<double> p) override;

  // y = L x (for tests and residual checks).
  void apply(const FaceField& c, std::span<const double> x, std::span<double> y) const;

  [[nodiscard]] const PressureSolverParams& params() const noexcept { return params_; }
  void set_params(const PressureSolverParams& p) noexcept override { params_ = p; }

 private:
  void precondition(double c_mean, std::span<const double> r, std::span<double> z);

  const Grid* grid_;
  PressureSolverParams params_;
  struct Fft;
  std::unique_ptr<Fft> fft_;
};

}  // namespace cgcm::gas
