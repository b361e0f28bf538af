#pragma once
// Volume-averaged, constant-density gas on the periodic MAC grid (paper §2.1, §2.2).
//
// Equations (eps = 1 - phi the gas volume fraction, rho = rho_g, u = u_g interstitial):
//   d eps/dt + div(eps u) = 0                                                   eq. (2.13)
//   rho eps (du/dt + u.grad u) = -grad p_g + div tau_g + Phi_d + rho eps g         eq. (2.14)
// solved in the conservative form d(rho eps u)/dt + div(rho eps u u) = ..., which with
// (2.13) is (2.14), so that the discrete gas momentum changes only by the coupling terms.
//
//   Periodic drive (§2.2): p_g = p_g'' + rho_bar g.x (= p_g'' - rho_bar |g| (z - z_o) for g
//   along -z), rho_bar the domain-averaged mixture density; p_g'' (pressure()) is periodic.
//
//   Gas-particle term, in the "lumped" form of Phi_d = -sum_cell f_{g->p} / V_c
//   (coupling.hpp): with f_{g->p,i} = -V_p grad p_g(x_i) + f_d,i,
//     Phi_d = phi grad p_g + K (U_s - u)          (phi, K, U_s mapped with the kernel)
//   so -grad p_g + Phi_d = -eps grad p_g - K u + S, S = K U_s (+ an explicit correction,
//   coupling.hpp). K is treated implicitly, so a drag relaxation time rho eps / K far
//   below dt is stable.
//
//   Viscous stress: tau_g = eps mu (grad u + grad u^T - (2/3) div u I) (ignored in the
//   particle force, as in the paper).
//
// Time step (dt given by the caller; cfl() reports the limits):
//   explicit convection + viscous stress by Adams-Bashforth 2 (Euler on the first step),
//   implicit drag, and a projection that is exact (not a splitting): with
//     u^{n+1} = uhat - A grad p'',  A = eps^{n+1} / (rho eps^{n+1}/dt + K)  (per face)
//   the discrete continuity  div(eps^{n+1} u^{n+1}) = -(eps^{n+1} - eps^n)/dt  gives
//     -div(eps A grad p'') = -(eps^{n+1} - eps^n)/dt - div(eps^{n+1} uhat)
//   solved by PressureSolver (FFT-preconditioned CG) to its stated tolerance.
//
// Void-fraction floor: every eps the gas uses is max(eps, eps_floor); default
// eps_floor = physics::kDragVoidFloor = 0.2, the drag laws' floor (so gas and particles see
// the same eps). It is reached only in cells crowded beyond random close packing
// (phi > 0.8 after smoothing); there the mapped volume is no longer conserved exactly,
// and the mean of the continuity source is removed so the periodic problem stays solvable.
#include <memory>
#include <span>

#include "solver/gas/cell_layout.hpp"
#include "solver/gas/distribution.hpp"
#include "solver/gas/grid.hpp"
#include "solver/gas/pressure_solver.hpp"
#include "solver/physics/drag.hpp"

namespace cgcm::gas {

struct GasProperties {
  double rho = 1.3;    // rho_g [kg/m^3] (Table 1)
  double mu = 1.8e-5;  // mu_g [Pa s] (Table 1)
};

struct GasParams {
  GasProperties gas{};
  Vec3 gravity{0.0, 0.0, -9.81};  // g [m/s^2]
  double eps_floor = physics::kDragVoidFloor;
  bool convection = true;  // div(rho eps u u)
  bool viscous = true;     // div tau_g
  PressureSolverParams pressure{};
};

// Domain decomposition (distribution.hpp): with a Distribution the solver holds one block of
// the grid (CellLayout, one ghost layer) and the step is the same sequence of operations on
// the owned cells, with a ghost fill before each stencil that reads past the block, a reverse
// sum after the flux sweeps that write into ghosts, global reductions, and the
// Distribution's pressure solver. Every field below is then in the block layout (a
// PhaseCoupling's too); GasState holds the owned cells only, x fastest over the block.

// What the particles impose on one gas step; filled by TwoWayCoupling::map (coupling.hpp).
struct PhaseCoupling {
  ScalarField eps_cell;       // eps^{n+1} at cell centres (before the floor)
  FaceField eps_face;         // eps^{n+1} on the faces of each component (before the floor)
  FaceField drag_coefficient; // K [kg/(m^3 s)] = sum_i W gamma_i / V_c (beta lumped onto the face)
  FaceField drag_source;      // S [N/m^3], explicit part of the drag density (K U_s + correction)
  double mixture_density = 0; // rho_bar [kg/m^3]
};

struct GasStepStats {
  PressureSolveStats pressure;
  double continuity_residual = 0.0;  // max_cells |div(eps u) + d eps/dt| * dt (dimensionless)
};

struct CflNumbers {
  double convective = 0.0;  // max |u_d| dt / h
  double viscous = 0.0;     // 6 nu dt / h^2 (keep below ~0.5 for the explicit AB2 viscous term)
};

// What a GasSolver needs to continue bit for bit (checkpoint / restart): the gas velocity,
// pressure (the next solve's first guess), void fractions, the Adams-Bashforth history of
// the explicit terms and the counters. Everything else is scratch rebuilt every step.
// Arrays hold the owned cells, x fastest (the whole grid, or this process's block).
struct GasState {
  FaceField u, eps_f, h_prev;
  ScalarField p, eps_c;
  double rho_bar = 0.0, dt_prev = 0.0, time = 0.0;
  std::size_t steps = 0;
};

class GasSolver {
 public:
  // dist == nullptr: the whole periodic grid on this process.
  GasSolver(const Grid& grid, GasParams params, std::shared_ptr<const Distribution> dist = nullptr);
  GasSolver(const GasSolver&) = delete;  // the pressure solver refers to grid_
  GasSolver& operator=(const GasSolver&) = delete;

  // The whole grid, and where this process's fields live in it.
  [[nodiscard]] const Grid& grid() const noexcept { return grid_; }
  [[nodiscard]] const CellLayout& layout() const noexcept { return layout_; }
  [[nodiscard]] const Distribution* distribution() const noexcept { return dist_.get(); }
  [[nodiscard]] const GasParams& params() const noexcept { return params_; }
  void set_pressure_params(const PressureSolverParams& p) { params_.pressure = p; solver_->set_params(p); }

  [[nodiscard]] GasState save_state() const;
  // Throws std::invalid_argument when the arrays do not fit this grid.
  void restore(GasState state);

  // Interstitial gas velocity u_g on the faces [m/s]; writable for initial conditions (on a
  // block, call refresh_ghosts() after writing it).
  [[nodiscard]] FaceField& velocity() noexcept { return u_; }
  [[nodiscard]] const FaceField& velocity() const noexcept { return u_; }
  // Periodic pressure p_g'' at cell centres [Pa].
  [[nodiscard]] const ScalarField& pressure() const noexcept { return p_; }
  // eps at cell centres and on faces as used (floored).
  [[nodiscard]] const ScalarField& void_fraction() const noexcept { return eps_c_; }
  [[nodiscard]] const FaceField& face_void_fraction() const noexcept { return eps_f_; }
  // rho_bar used by the last step (rho_g before any coupled step).
  [[nodiscard]] double mixture_density() const noexcept { return rho_bar_; }
  [[nodiscard]] double time() const noexcept { return time_; }
  [[nodiscard]] std::size_t steps() const noexcept { return steps_; }

  // Set eps (cell centres and faces) without a continuity source, e.g. at start-up.
  void set_void_fraction(const ScalarField& eps_cell, const FaceField& eps_face);
  // Ghost values of u, eps and p from the cells they stand for (a block; no-op on the whole grid).
  void refresh_ghosts();

  // One gas step of length dt; coupling == nullptr: single phase with the current eps.
  GasStepStats step(double dt, const PhaseCoupling* coupling = nullptr);

  // d p_g''/dx_d on the lower d-face of cell c [Pa/m] (c owned).
  [[nodiscard]] double pressure_gradient(int d, std::size_t c) const noexcept {
    return (p_[c] - p_[layout_.lower(c, d)]) / grid_.h();
  }
  // Whole-domain values (collective on a block):
  // total gas momentum sum_faces rho eps u V_c per component [kg m/s];
  [[nodiscard]] Vec3 momentum() const;
  // sum_faces (1/2) rho eps u^2 V_c [J];
  [[nodiscard]] double kinetic_energy() const;
  // max_c |div(eps u)| [1/s] at the current state;
  [[nodiscard]] double max_divergence() const;
  [[nodiscard]] CflNumbers cfl(double dt) const;

 private:
  void explicit_terms(FaceField& h) const;  // convection + viscous at the current state
  // div(eps_f_ v) at cell c, ih = 1/h: the one discrete divergence of eq. (2.13)
  [[nodiscard]] double div_eps(const FaceField& v, std::size_t c, double ih) const noexcept;
  // the steps of step(), in order
  void check_coupling(const PhaseCoupling& coupling) const;
  void predict_momentum(double dt, const PhaseCoupling* coupling, const FaceField& h, double c1, double c0,
                        double rho_bar);
  void continuity_source(double dt, const PhaseCoupling* coupling);
  void correct_velocity();
  [[nodiscard]] double continuity_residual(double dt) const;
  // halo operations on one field (no-ops on the whole grid)
  void fill(std::vector<double>& f) const;
  void fill(FaceField& f) const;
  [[nodiscard]] double global_sum(double local) const { return dist_ ? dist_->sum(local) : local; }
  [[nodiscard]] double global_max(double local) const { return dist_ ? dist_->max(local) : local; }

  Grid grid_;
  CellLayout layout_;
  std::shared_ptr<const Distribution> dist_;
  std::unique_ptr<LatticeHalo> halo_;  // one ghost layer (null on the whole grid)
  GasParams params_;
  std::unique_ptr<PressureSolve> solver_;
  FaceField u_, eps_f_, h_prev_, coeff_, uhat_, a_;
  ScalarField p_, eps_c_, rhs_, deps_dt_;
  double rho_bar_;
  double dt_prev_ = 0.0;
  double time_ = 0.0;
  std::size_t steps_ = 0;
};

}  // namespace cgcm::gas
