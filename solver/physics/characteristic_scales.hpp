#pragma once
// The characteristic quantities of Table 1 -- the ONE place cgcm computes them:
//   tau_p^St = rho_p d^2 / (18 mu_g)                       Stokes relaxation time
//   v_t      : m_p g (1 - rho_g/rho_p) = |f_d(v_t)|, eps = 1, Wen & Yu (errata #15)
//   Fr_p     = v_t^2 / (g d)
//   Re_p     = rho_g v_t d / mu_g
//   St_p     = (1/18) (rho_p/rho_g) Re_p                  (= tau_p^St v_t / d)
//   F_coh^max = A^R d / (24 s_min^2)                       eq. (3.25), errata #1
//   Bo*      = F_coh^max / (m_p g),  m_p = rho_p pi d^3 / 6
// and Table 1 itself (every case, printed values with their printed resolution).

#include <optional>
#include <string_view>
#include <vector>

#include "solver/physics/drag.hpp"
#include "solver/physics/modified_cohesion.hpp"
#include "solver/physics/terminal_velocity.hpp"

namespace cgcm::physics {

struct ScaleInputs {
  double d = 75e-6;       // particle diameter [m]
  double rho_p = 1500.0;  // particle material density [kg/m^3]
  double g = 9.81;        // |gravity| [m/s^2]
  double rho_g = 1.3;     // gas density [kg/m^3]
  double mu_g = 1.8e-5;   // gas viscosity [Pa s]
  double hamaker = 0.0;   // real Hamaker constant A^R [J]; 0 = non-cohesive (Bo* = 0)
  double s_min = 1e-9;    // s_min^R [m]
  DragLaw drag{};         // law for v_t; Wen & Yu as in Table 1
  Buoyancy buoyancy = Buoyancy::included;  // errata #15; see table1 note on v_t
};

struct CharacteristicScales {
  double particle_mass = 0.0;  // m_p [kg]
  double tau_st = 0.0;         // tau_p^St [s]
  double v_t = 0.0;            // terminal velocity [m/s]
  double froude = 0.0;         // Fr_p [-]
  double reynolds = 0.0;       // Re_p [-]
  double stokes = 0.0;         // St_p [-]
  double f_coh_max = 0.0;      // F_coh^max [N]
  double bond = 0.0;           // Bo* [-]
};

[[nodiscard]] double stokes_relaxation_time(double d, double rho_p, double mu_g) noexcept;
// eq. (3.25) (errata #1): A d / (24 s_min^2), the s -> 0 limit of eq. (2.9) for equal spheres.
[[nodiscard]] double max_cohesive_force(double hamaker, double d, double s_min) noexcept;

// Throws std::invalid_argument (from terminal_velocity) for unphysical inputs, or for g <= 0
// (Fr_p and Bo* need gravity).
[[nodiscard]] CharacteristicScales characteristic_scales(const ScaleInputs& in);

// ---- Table 1 --------------------------------------------------------------------------
// One printed number of Table 1. `resolution` is one unit in its last printed digit
// (0.219 -> 0.001; trailing zeros of integers read as not significant: 2130 -> 10), so
// a computed value reproduces it "at printed precision" when |computed - value| <= resolution/2.
// erratum != 0 names the errata.md entry under which cgcm does NOT expect that.
struct PrintedValue {
  double value = 0.0;
  double resolution = 0.0;
  int erratum = 0;
  std::string_view note{};
};

struct Table1Case {
  std::string_view name;         // e.g. "d75_g9.81", "d75_A1e-18"
  std::string_view description;  // human-readable
  ScaleInputs inputs;
  // Quantities Table 1 prints for this case (absent: not printed for it).
  std::optional<PrintedValue> tau_st, v_t, froude, reynolds, stokes, bond;
};

// Non-cohesive (d, g) cases: d75_g9.81, d150_g9.81, d300_g9.81, d75_g2.45 (hamaker = 0);
// cohesive Bond-number cases at d = 75 um, g = 9.81: d75_A1e-19, d75_A1e-18, d75_A4e-18
// (errata #16: the third is in Table 1 only).
[[nodiscard]] const std::vector<Table1Case>& table1_cases();
// nullptr if no case has that name.
[[nodiscard]] const Table1Case* find_table1_case(std::string_view name) noexcept;

// Table 1's modified-cohesion parameters (eqs. 2.11-2.12): inputs and the printed
// s_min^S = 1.641e-7 m, s_o = 1.548e-7 m (d = 75 um).
struct Table1Cohesion {
  ModifiedCohesionInputs inputs;
  PrintedValue s_min_soft;
  PrintedValue s_o;
};
[[nodiscard]] const Table1Cohesion& table1_modified_cohesion();

}  // namespace cgcm::physics
