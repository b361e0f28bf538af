#pragma once
// Re-derivation of the Table 2 coefficients (Gu et al. 2019) from binned simulation data,
// the paper's method made reusable. Every fit, its table, columns, model and regime rule is
// documented in figures/fit/README.md. The models are the closures of closures/ evaluated
// with the coefficient under fit (errata readings included).
//
// Order (each fit uses the coefficients fitted before it; where one of those could not be
// determined, the published value is used and the coefficient's `notes` say so):
//   g0        phi_c, alpha_g0              pressure.csv          (non-cohesive)
//   mu_b      alpha_mub_com, alpha_mub_dil bulk_viscosity.csv    (non-cohesive)
//   mu_s      alpha_mus_g, alpha_0         shear_viscosity.csv   (non-cohesive, two branches)
//   J         alpha_Jg, alpha_J0, alpha_Ju pte_balance.csv       (non-cohesive, two branches)
//   coh_pressure alpha_coh1, alpha_coh2, phi_a   pressure.csv    (cohesive)
//   yield     f_phi_c3..c0, alpha_w        shear_viscosity.csv   (cohesive)
//   e_coh     alpha_e, alpha_coh3          pte_balance.csv       (cohesive)
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "figures/fit/fit_input.hpp"
#include "figures/fit/nonlinear_least_squares.hpp"

namespace cgcm::fit {

struct CoefficientFit {
  std::string name;       // as in closures::Parameters ("phi_c", "alpha_mus_g", "f_phi_c3", ...)
  std::string group;      // "g0", "mu_b", "mu_s", "J", "coh_pressure", "yield", "e_coh"
  std::string equation;   // "eq. (3.6)", ...
  double published = std::numeric_limits<double>::quiet_NaN();
  bool determined = false;
  std::string reason;     // why not determined
  double value = std::numeric_limits<double>::quiet_NaN();
  double se = std::numeric_limits<double>::quiet_NaN();
  double ci_low = std::numeric_limits<double>::quiet_NaN(), ci_high = std::numeric_limits<double>::quiet_NaN();
  std::size_t bins = 0, runs = 0, skipped = 0, dof = 0;
  double chi2_dof = std::numeric_limits<double>::quiet_NaN();
  bool se_scaled = false; // se multiplied by sqrt(chi2/dof) (chi2/dof > 1)
  std::string source;     // table and columns
  std::string notes;      // regime, inputs taken from other fits, skipped rows
  // The 95 % interval is wider than the value's magnitude (the interval contains 0 or more):
  // the data do not constrain the coefficient.
  [[nodiscard]] bool unconstrained() const noexcept { return determined && 0.5 * (ci_high - ci_low) >= std::abs(value); }
  [[nodiscard]] bool published_inside_ci() const noexcept {
    return determined && published >= ci_low && published <= ci_high;
  }
};

struct FitOptions {
  double level = 0.95;      // confidence level of the intervals (Student t with the fit's dof)
  DataRequirement req{3};   // at least max(p + 1, 3) bins per fit
  // alpha_Ju uses the collisional bins with alpha_J0 J_0 * slope_margin <= alpha_Jg J_g: near
  // the crossover J_0 + J_u div u_s crosses J_g within the div range and the slope mixes both.
  double slope_margin = 2.0;
};

struct FitReport {
  std::filesystem::path index_file;  // absolute; the reports print only its name and the profile
  std::string profile;
  double mesh_d = 3.0;
  double level = 0.95;
  std::size_t runs_non_cohesive = 0, runs_cohesive = 0;
  std::vector<CoefficientFit> coefficients;
  std::vector<std::string> notes;  // run-level problems (missing tables, ...)
  [[nodiscard]] const CoefficientFit& at(const std::string& name) const;  // throws std::out_of_range
};

// The fit groups in order, and every coefficient name (for --only).
[[nodiscard]] const std::vector<std::string>& fit_groups();
[[nodiscard]] std::vector<std::string> coefficient_names();

[[nodiscard]] FitReport fit_table2(const FitInput& input, const FitOptions& options = {});

}  // namespace cgcm::fit
