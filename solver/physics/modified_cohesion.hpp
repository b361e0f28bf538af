#pragma once
// Van der Waals cohesion laws of the paper, built on F_vdw of eq. (2.9)
// (van_der_waals.hpp):
//   eq. (2.8)  plain model: plateau F_vdw(A, s_min) for s <= s_min, F_vdw(A, s) up to s_max;
//   eq. (2.10) modified model (Gu, Ozel & Sundaresan 2016a) for a soft Young's modulus,
//              with s_min^S and s_o from eqs. (2.11)-(2.12), read as errata #9:
//                theta = (Y^S/Y^R)^(2/5),  A^S = theta A^R,
//                (2.11)  theta F_vdw(1, s_min^R) = F_vdw(1, s_min^S - s_o)
//                (2.12)  F_vdw(1, s_min^R) s_min^R + int_{s_min^R}^{s_max} F_vdw(1, s) ds
//                      = theta F_vdw(1, s_min^R) s_min^S + int_{s_min^S}^{s_max} F_vdw(1, s - s_o) ds
//              A^R cancels, so the parameters depend on (Y^S/Y^R, s_min^R, r_i, r_k) only.
//              (2.12) equates the work of separating a pair from contact to s_max
//              (cohesive energy) between the real and the soft model.
// Every force here is the MAGNITUDE of the attraction (the vector is -f n_ik, eq. 2.8);
// s is the surface gap, s <= 0 (overlap, contact) takes the plateau value, and the
// force is 0 for s >= s_max = (r_i + r_k)/4.

#include <stdexcept>

#include "solver/physics/van_der_waals.hpp"

namespace cgcm::physics {

// Hamaker (1937) interaction energy of two spheres at surface gap s > 0 (negative):
//   U(s) = -(A/6) [ 2 r_i r_k / P + 2 r_i r_k / (P + 4 r_i r_k) + ln(P / (P + 4 r_i r_k)) ],
//   P = s (2 (r_i + r_k) + s)  (= c^2 - (r_i + r_k)^2, c the centre distance).
// dU/ds = F_vdw(A, s) of eq. (2.9) exactly, so it is the antiderivative used below.
[[nodiscard]] double vdw_potential(double hamaker, double s, double r_i, double r_k) noexcept;

// Closed-form work int_{s_a}^{s_b} F_vdw(A, s) ds = U(s_b) - U(s_a), 0 < s_a, s_b.
[[nodiscard]] double vdw_work(double hamaker, double s_a, double s_b, double r_i, double r_k) noexcept;

// eq. (2.8): F_vdw(A, s_min) for s <= s_min, F_vdw(A, s) for s_min < s < s_max, 0 beyond.
[[nodiscard]] double plain_vdw_force(double hamaker, double s, double r_i, double r_k, double s_min) noexcept;

struct ModifiedCohesionInputs {
  double young_real = 7.0e10;  // Y^R [Pa] (Table 1)
  double young_soft = 1.0e6;   // Y^S [Pa] (Table 1)
  double s_min_real = 1.0e-9;  // s_min^R [m] (Table 1)
  double r_i = 37.5e-6;        // radii of the pair [m] (Table 1: d = 75 um)
  double r_k = 37.5e-6;
};

// Solution of eqs. (2.11)-(2.12) for one pair geometry.
struct ModifiedCohesion {
  double theta = 1.0;               // (Y^S/Y^R)^(2/5) [-], errata #9
  double s_min_soft = 0.0;          // s_min^S [m]: plateau/tail switch of eq. (2.10)
  double s_o = 0.0;                 // s_o [m]: shift of the tail, F_vdw(A^R, s - s_o)
  double A_soft_over_A_real = 1.0;  // A^S/A^R [-] (= theta): plateau is F_vdw(A^S, s_min^R)
  double s_min_real = 0.0;          // s_min^R [m], copied from the inputs (plateau gap)
  double s_max = 0.0;               // (r_i + r_k)/4 [m], the cut-off the solution used
};

// Thrown when eqs. (2.11)-(2.12) have no solution for the inputs.
class ModifiedCohesionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Solves (2.11) for delta = s_min^S - s_o (F_vdw decreases monotonically in s, bracket
// [s_min^R, s_max]), then (2.12) for s_o (its residual increases monotonically in s_o on
// [0, s_max - delta]), both by TOMS 748 (Boost.Math, root_finding.hpp) to ~1e-15 relative, with the integrals in
// closed form (vdw_work). Throws std::invalid_argument for non-positive inputs or
// Y^S > Y^R, ModifiedCohesionError if either equation has no root (e.g. Y^S/Y^R so small
// that even a plateau up to s_max cannot hold the real cohesive energy).
// Y^S = Y^R gives theta = 1, s_min^S = s_min^R, s_o = 0.
[[nodiscard]] ModifiedCohesion solve_modified_cohesion(const ModifiedCohesionInputs& in);

// Cohesive energies per unit Hamaker constant (both sides of eq. 2.12), dimensionless
// real model (left) and soft model (right) for given parameters.
[[nodiscard]] double cohesive_energy_real(double s_min_real, double r_i, double r_k) noexcept;
[[nodiscard]] double cohesive_energy_soft(const ModifiedCohesion& m, double r_i, double r_k) noexcept;

// eq. (2.10): F_vdw(A^S, s_min^R) = theta F_vdw(A^R, s_min^R) for s <= s_min^S,
// F_vdw(A^R, s - s_o) for s_min^S < s < s_max, 0 for s >= s_max. Continuous at s_min^S
// by eq. (2.11). `m` must come from solve_modified_cohesion for this (r_i, r_k).
[[nodiscard]] double modified_vdw_force(double hamaker_real, double s, double r_i, double r_k,
                                        const ModifiedCohesion& m) noexcept;

}  // namespace cgcm::physics
