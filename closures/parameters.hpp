#pragma once
// The one parameter struct of the closures: material and gas properties of Table 1 and
// the model coefficients of Table 2 (Gu et al. 2019), all with the paper's values as
// defaults and all overridable. SI units throughout.

namespace cgcm::closures {

// What to do with phi at or above the jamming fraction phi_c, where g0 (eq. 3.6), the
// cohesive pressure (3.28) and tau_y (3.31) diverge (errata #21).
enum class JammingRule {
  cap,     // evaluate at phi_c - jamming_margin (default: finite, large, monotone)
  reject,  // evaluate() throws std::domain_error naming phi and phi_c
};

// Which published form of the cohesive pseudo-thermal-energy balance (errata #5).
enum class CohesivePteForm {
  table2,  // -sigma:grad u = min(J_g, J_c)(e_coh) + alpha_coh3 tau_y W(x)/x sqrt(T)/d   (default)
  eq334,   // -sigma:grad u - gammadot tau_y W(x)/x = min(J_g, J_c)(e_coh)            eq. (3.34)
};

struct Parameters {
  // ---- particles and gravity (Table 1)
  double d = 75e-6;        // particle diameter [m]
  double rho_s = 1500.0;   // particle material density rho_s = rho_p [kg/m^3] (errata #22)
  double e_p = 0.9;        // normal restitution coefficient [-]
  double mu_p = 0.5;       // sliding friction coefficient [-] (errata #7)
  double g = 9.81;         // |gravity| [m/s^2]
  double hamaker = 0.0;    // real Hamaker constant A^R [J]; 0 = non-cohesive
  double s_min = 1e-9;     // minimum separation for the real Young's modulus s_min^R [m]
  // ---- gas (Table 1); used for the scalings (v_t, tau_p^St), not by Table 2 itself
  double rho_g = 1.3;      // gas density [kg/m^3]
  double mu_g = 1.8e-5;    // gas viscosity [Pa s]

  // ---- Table 2 model coefficients (for mu_p = 0.5, e_p = 0.9)
  double phi_c = 0.61;          // jamming volume fraction, eq. (3.6)
  double alpha_g0 = 0.58;       // eq. (3.6)
  double alpha_mub_com = 1.5;   // bulk viscosity, compaction (div u_s < 0), eq. (3.8)
  double alpha_mub_dil = 1.0;   // bulk viscosity, dilation (div u_s >= 0), eq. (3.8)
  double alpha_mus_g = 8.0;     // low-T shear viscosity, eq. (3.12)
  double alpha_0 = 1.6;         // high-T shear viscosity, eq. (3.10)
  double alpha_Ju = 3.5;        // eq. (3.19)
  double alpha_Jg = 45.0;       // eq. (3.22)
  double alpha_coh1 = 3e-3;     // eq. (3.26)
  double alpha_coh2 = 3.4e-3;   // eq. (3.27)
  double phi_a = 0.2;           // eq. (3.27)
  double alpha_w = 14.0;        // fluidity argument x = alpha_w rho_s T / tau_y, §3.2.2
  double alpha_coh3 = 1.2;      // Table 2 cohesive PTE dissipation
  double alpha_e = 1e-7;        // eq. (3.33)
  // f_phi(phi) = phi (c3 phi^3 + c2 phi^2 + c1 phi + c0), eq. (3.31)
  double f_phi_c3 = 0.0249, f_phi_c2 = -0.0215, f_phi_c1 = 0.0048, f_phi_c0 = 0.0005;

  // ---- edge-case rules
  JammingRule jamming_rule = JammingRule::cap;
  double jamming_margin = 1e-4;  // phi is capped at phi_c - jamming_margin
  CohesivePteForm cohesive_pte_form = CohesivePteForm::table2;
};

// A local homogeneous state of the particle phase.
struct State {
  double phi = 0.0;        // particle volume fraction [-]
  double T = 0.0;          // granular temperature [m^2/s^2], eq. (2.16)
  double div_us = 0.0;     // rate of dilation div u_s [1/s] (< 0 compaction, errata #13)
  double gamma_dot = 0.0;  // shear rate sqrt(2 S:S) [1/s]
};

}  // namespace cgcm::closures
