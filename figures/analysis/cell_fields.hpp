#pragma once
// Per-cell coarse-grained fields of one snapshot on a periodic mapping mesh (Gu et al.
// 2019, section 2.2, eqs. 2.15-2.16 with errata #2; section 3 eqs. 3.2, 3.9). Every
// formula is repeated in figures/analysis/README.md. Units SI. With V_c the cell volume,
// w_ic the fraction of particle i mapped to cell c (mapping_mesh.hpp), m_i, V_i, v_i:
//
//   N_c      = sum_i w_ic                                       (particles in the cell)
//   phi_c    = sum_i w_ic V_i / V_c                             so sum_c phi_c V_c = sum_i V_i
//   rho_s,c  = sum_i w_ic m_i / sum_i w_ic V_i                  (material density)
//   u_s,c    = sum_i w_ic m_i v_i / sum_i w_ic m_i              (mass-weighted)
//   c_i      = v_i - u_s(x_i),  u_s(x_i) trilinear from the cell centres (periodic)
//   T_c      = sum_i w_ic m_i |c_i|^2 / (3 sum_i w_ic m_i)      (2.16; errata #2: = (1/(3 N)) sum |c|^2
//                                                                monodisperse, mass-weighted otherwise)
//   sigma_kin,c = (1/V_c) sum_i w_ic m_i c_i (x) c_i            (2.15, kinetic part)
//   sigma_col,c = (1/V_c) sum_pairs (1/2)(w_ic + w_jc) r_ij (x) f_ij   (2.15, contact + cohesion virial,
//                 r_ij = x_i - x_j, f_ij force on i from j; PairSplit::half_half, the default)
//   sigma_c  = sigma_kin,c + sigma_col,c                        (compressive positive, errata #23)
//   (grad u)_ab = d u_b / d x_a by central differences of u_s between the neighbour cells (periodic)
//   div u    = tr(grad u);  S = (grad u + grad u^T)/2 - (div u / 3) I   (3.2);  gamma_dot = sqrt(2 S:S)
//   production = -sigma : grad u = -sum_ab sigma_ab (grad u)_ab         (3.14)
//   tau = -sigma + (1/3) tr(sigma) I;  mu_s,c = tau:(2S) / (2S):(2S)    (3.9)
//   tau_s,c = mu_s,c gamma_dot = tau:(2S) / (2 gamma_dot)              (the shear stress of 3.29)
//             and its parts of sigma_kin and of sigma_gap (the pairs not in contact: cohesion alone)
//   Z_c      = sum_i w_ic z_i / N_c, z_i = recorded pairs of i with in_contact = 1
//   Phi_g,c  = (1/V_c) sum_i w_ic (f_ext,i - m_i a_c) . c_i   (the gas's work on the fluctuations,
//              the gas-particle term of the PTE balance that eq. 3.14 leaves out: production +
//              Phi_g = J_coll + transport; f_ext,i = force_i - sum of its pair forces (gas,
//              gravity), a_c = sum_i w_ic f_ext,i / sum_i w_ic m_i, so that uniform accelerations
//              such as gravity do no work on c); 0 in a snapshot without gas fields
//   u_slip,c = |u_g,c - u_s,c| when a gas velocity per cell is given (NaN otherwise)
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "figures/analysis/mapping_mesh.hpp"
#include "solver/io/cell_fields.hpp"
#include "solver/io/snapshot.hpp"

namespace cgcm::analysis {

using Tensor = Eigen::Matrix3d;

// How a pair's virial r_ij (x) f_ij is attributed to cells (README "pairs straddling a face").
enum class PairSplit {
  half_half,       // half with particle i's weights, half with particle j's (default): every
                   // pair counted once in total, sum_c sigma_col,c V_c = sum_pairs r (x) f
  same_cell_only,  // eq. (2.15) literally: only pairs whose centres lie in the same cell, all
                   // of r (x) f to that cell; pairs straddling a face are dropped
};

struct CellFieldOptions {
  Mapping mapping = Mapping::divided;
  PairSplit pair_split = PairSplit::half_half;
};

struct CellFields {
  std::size_t n_cells = 0;
  double cell_volume = 0.0;
  std::vector<double> count, mass, phi, rho_s, T, Z, u_slip;
  std::vector<Vec3> u_s;
  std::vector<Tensor> sigma_kin, sigma_col, sigma;
  std::vector<Tensor> sigma_gap;  // the part of sigma_col from pairs not in contact (cohesion across a gap)
  std::vector<double> gas_work;  // Phi_g,c [W/m^3]
  // Valid where the cell and its 6 neighbours hold particles (gradient_valid = 1); NaN else.
  std::vector<unsigned char> gradient_valid;
  std::vector<Tensor> grad_u, S;
  std::vector<double> div_u, gamma_dot, production, mu_s_num, mu_s_den, mu_s, tau_s;
  std::vector<double> tau_s_kin, tau_s_gap;  // tau_s of sigma_kin and of sigma_gap alone
  // Diagnostics.
  std::size_t pairs_used = 0, pairs_dropped = 0;  // same_cell_only drops straddling pairs
  std::size_t particles_interpolation_fallback = 0;  // stencil of 8 empty cells (see README)
};

// Per-cell fields of `snapshot`; u_gas (optional, n_cells values, same mesh order) gives
// u_slip. Throws std::invalid_argument for a contact naming an unknown id or a u_gas of the
// wrong size.
[[nodiscard]] CellFields compute_cell_fields(const io::Snapshot& snapshot, const MappingMesh& mesh,
                                             const CellFieldOptions& options = {},
                                             std::span<const Vec3> u_gas = {});

// ⅓ tr(sigma) and the kinetic part ⅓ tr(sigma_kin) (the pressure-like traces of 3.3).
[[nodiscard]] inline double third_trace(const Tensor& t) noexcept { return t.trace() / 3.0; }

// The fields as cgcm_io arrays for write_fields_vti (names: phi, N, rho_s, u_s, T, p, p_kin,
// sigma_diag (xx, yy, zz), sigma_offdiag (xy, xz, yz, symmetric part), div_u, gamma_dot,
// production, mu_s, Z, u_slip, gradient_valid). The returned storage owns the values.
struct FieldArrays {
  std::vector<io::CellField> fields;
  [[nodiscard]] std::vector<io::FieldView> views() const;
};
[[nodiscard]] FieldArrays field_arrays(const CellFields& f);

}  // namespace cgcm::analysis
