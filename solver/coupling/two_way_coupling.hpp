#pragma once
// Two-way gas-particle coupling (paper §2.1): particle -> grid mapping of phi and of the
// drag, and grid -> particle interpolation of u_g, eps and grad p_g.
//
// Per particle i (volume V_p = 4/3 pi r^3, diameter d = 2 r):
//   f_{g->p,i} = -V_p grad p_g(x_i) + f_d,i                               (§2.1, tau_g ignored)
//   grad p_g   = grad p_g'' + rho_bar g                                    (§2.2)
//   f_d,i      = gamma_i (u_g(x_i) - v_i),  gamma_i = DragLaw::coefficient({d, eps(x_i), |u_g^n(x_i) - v_i|, rho_g, mu_g})
// gamma_i is the drag.hpp coefficient: f_d EXCLUDES the -V_p grad p_g part, eps enters
// through Re = eps rho_g |w| d / mu_g and the voidage factor (Wen & Yu: eps^-2.65;
// Beetstra: eps F(phi, Re)); see solver/physics/drag.hpp for the exact forms.
// The slip magnitude in gamma_i is taken from the gas velocity BEFORE the gas step (lagged
// nonlinearity), the velocity difference in f_d from the gas velocity AFTER it, with the
// particle velocity of the mapping time; the force is then held over the DEM sub-steps.
//
// Mapping (kernel.hpp, same weights W for both directions), per MAC location:
//   phi      = sum_i W V_p / V_c                (cells and, separately, each face family)
//   K        = sum_i W gamma_i / V_c            (faces of component d; = beta lumped on the face)
//   S        = sum_i W gamma_i (v_i - u^n(x_i)) / V_c + K u^n
//   rho_bar  = rho_g (1 - sum V_p / V) + sum m_i / V
// The gas then feels  -eps grad p_g + S - K u^{n+1}  (gas_solver.hpp), i.e.
//   drag part:     -sum_i W f_d,i / V_c  + K (u^n - u^{n+1})      -> exact at steady state
//   pressure part: +phi grad p_g, the row-sum ("lumped") form of sum_i W V_p grad p_g(x_i) / V_c
// and, because interpolation is the transpose of the mapping, the domain totals cancel
// exactly:  sum_faces (gas force) V_c + sum_i f_{g->p,i} = 0 to round-off, for any
// pressure-solver tolerance (as long as no eps hits the floor). This is the paper's
// Phi_d = -sum_cell f_{g->p} / V_c, with the per-cell equality exact for the drag at
// steady state and for the pressure force wherever grad p_g is uniform over the kernel.
//
// Domain decomposition (gas/distribution.hpp): with a Distribution each process maps its
// owned particles into its block padded by kernel.hpp's kBlockLayers, the ghost layers are
// summed into the neighbours' cells, and interpolation reads a padded copy whose ghosts
// come from them; sums over particles (V_p, m for rho_bar) are global. The fields are then
// in the gas's block layout, and the point interpolations below are not available.
#include <memory>
#include <span>
#include <vector>

#include "solver/gas/gas_solver.hpp"
#include "solver/coupling/kernel.hpp"
#include "solver/coupling/particle_view.hpp"
#include "solver/physics/drag.hpp"

namespace cgcm::coupling {

using gas::FaceField;
using gas::GasSolver;
using gas::GasStepStats;
using gas::PhaseCoupling;
using gas::ScalarField;

struct CouplingParams {
  physics::DragLaw drag{};                      // Wen & Yu (the paper's) by default
  MappingKernel kernel = MappingKernel::tsc;    // see kernel.hpp
};

class TwoWayCoupling {
 public:
  // dist == nullptr: the whole periodic grid on this process; else the same Distribution as the gas's.
  TwoWayCoupling(const Grid& grid, CouplingParams params = {}, std::shared_ptr<const gas::Distribution> dist = nullptr);

  // Particle -> grid at the current particle state and the current gas velocity (u^n);
  // fills fields() for the next GasSolver::step and stores what particle_forces needs.
  void map(const ParticleView& p, const GasSolver& gas);
  // map() and set the gas eps without a continuity source (start-up).
  void initialize(const ParticleView& p, GasSolver& gas);
  [[nodiscard]] const PhaseCoupling& fields() const noexcept { return fields_; }

  // f_{g->p,i} for the particles of the last map(), with the gas state after its step.
  void particle_forces(const GasSolver& gas, std::span<Vec3> force) const;

  // map(), gas.step(dt, &fields()), particle_forces(): one coupled gas step.
  GasStepStats step(const ParticleView& p, GasSolver& gas, double dt, std::span<Vec3> force);

  // ---- interpolation to any point (grid -> particle; the whole grid only) ----
  [[nodiscard]] Vec3 gas_velocity_at(const GasSolver& gas, const Vec3& x) const;
  // eps = 1 - phi interpolated from the cell-centred phi of the last map().
  [[nodiscard]] double void_fraction_at(const Vec3& x) const;
  // grad p_g = grad p_g'' + rho_bar g at x, with the gas's last rho_bar.
  [[nodiscard]] Vec3 pressure_gradient_at(const GasSolver& gas, const Vec3& x) const;

  // ---- per particle, from the last map() ----
  [[nodiscard]] std::span<const double> drag_coefficients() const noexcept { return gamma_; }
  [[nodiscard]] std::span<const double> particle_void_fractions() const noexcept { return eps_p_; }
  // Cell-centred phi of the last map() (unfloored).
  [[nodiscard]] const ScalarField& solid_fraction() const noexcept { return phi_c_; }
  // sum_cells phi V_c and sum_i V_p of the last map() [m^3] (whole domain).
  [[nodiscard]] double mapped_solid_volume() const;
  [[nodiscard]] double particle_volume() const noexcept { return particle_volume_; }

  [[nodiscard]] const CouplingParams& params() const noexcept { return params_; }
  [[nodiscard]] const Grid& grid() const noexcept { return grid_; }

 private:
  // the three sweeps (coupling.cpp), N = nodes per direction; compiled per instruction set
  template <int N> CGCM_SIMD_CLONES void map_solid(const ParticleView& p, const GasSolver& gas);
  template <int N> CGCM_SIMD_CLONES void map_drag(const ParticleView& p, const GasSolver& gas);
  template <int N> CGCM_SIMD_CLONES void forces(const GasSolver& gas, std::span<Vec3> force) const;

  void require_whole_grid(const char* what) const;

  Grid grid_;
  CouplingParams params_;
  std::shared_ptr<const gas::Distribution> dist_;
  gas::CellLayout layout_;
  std::unique_ptr<gas::LatticeHalo> halo_;  // kBlockLayers (null on the whole grid)
  PhaseCoupling fields_;
  ScalarField phi_c_;
  FaceField phi_f_;
  PaddedLayout pad_;
  // padded scratch lattices (kernel.hpp), per MAC location: phi (map_solid), phi_c (map_drag);
  // per face family: u^n (map_solid) and two fields interleaved: (K, S) (map_drag),
  // (grad p_g'', u_g) (particle_forces)
  std::array<std::vector<double>, 4> pad_one_;
  std::array<std::vector<double>, 3> pad_u_;
  mutable std::array<std::vector<double>, 3> pad_pair_;
  std::vector<ParticleStencil> st_;  // kernel weights of the last map(), one evaluation per particle
  std::vector<Vec3> v_, u_old_;
  std::vector<double> gamma_, eps_p_, vol_;
  double particle_volume_ = 0.0;
};

}  // namespace cgcm::coupling
