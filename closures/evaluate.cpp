#include "closures/evaluate.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "closures/cohesive.hpp"
#include "closures/lun1984.hpp"
#include "closures/non_cohesive.hpp"

namespace cgcm::closures {

NonCohesiveClosures evaluate_non_cohesive(const State& s, const Parameters& p) noexcept {
  const double e = effective_restitution(p);
  NonCohesiveClosures c{};
  c.g0 = radial_distribution(s.phi, p);
  c.p = pressure(s.phi, s.T, p);
  c.mu_b = bulk_viscosity(s.phi, s.T, s.div_us, p);
  c.mu_s_g = shear_viscosity_gravitational(s.phi, s.T, p);
  c.mu_s_c = shear_viscosity_collisional(s.phi, s.T, p);
  c.mu_s = std::min(c.mu_s_g, c.mu_s_c);
  c.J_0 = dissipation_J0(s.phi, s.T, e, p);
  c.J_u = dissipation_Ju(s.phi, s.T, e, p);
  c.J_coll_g = dissipation_gravitational(s.phi, s.T, e, p);
  c.J_coll_c = dissipation_collisional(s.phi, s.T, s.div_us, e, p);
  c.J_coll = std::min(c.J_coll_g, c.J_coll_c);
  return c;
}

CohesiveClosures evaluate_cohesive(const State& s, const Parameters& p) {
  // Each ingredient once: tau_y, then one Lambert W for the fluidity factor W(x)/x.
  CohesiveClosures c{};
  c.p = cohesive_pressure(s.phi, s.T, p);
  c.tau_y = yield_stress(s.phi, p);
  c.x = c.tau_y > 0.0 ? p.alpha_w * p.rho_s * regularised_T(s.T) / c.tau_y : std::numeric_limits<double>::infinity();
  c.W_over_x = std::isinf(c.x) ? 0.0 : lambert_w0_over_x(c.x);
  const double excess = c.tau_y * c.W_over_x;  // = cohesive_excess_shear_stress
  c.shear_stress = shear_viscosity(s.phi, s.T, p) * std::abs(s.gamma_dot) + excess;
  c.e_coh = cohesive_restitution(s.T, p);
  c.dissipation = cohesive_dissipation_given_excess(s.phi, s.T, s.div_us, s.gamma_dot, excess, p);
  return c;
}

namespace {

void require(bool ok, const std::string& field, double value, const std::string& allowed) {
  if (!ok) {
    throw std::invalid_argument("closures: " + field + " = " + std::to_string(value) + " is outside the allowed range " +
                                allowed);
  }
}

}  // namespace

void validate(const State& s, const Parameters& p) {
  require(std::isfinite(s.phi) && s.phi >= 0.0, "phi", s.phi, "[0, phi_c)");
  if (s.phi >= p.phi_c && p.jamming_rule == JammingRule::reject) {
    throw std::domain_error("closures: phi = " + std::to_string(s.phi) + " is at or above the jamming fraction phi_c = " +
                            std::to_string(p.phi_c) + " (g0, eq. 3.6, diverges); use JammingRule::cap to cap it at phi_c - " +
                            std::to_string(p.jamming_margin));
  }
  require(std::isfinite(s.T) && s.T >= 0.0, "T", s.T, "[0, inf) m^2/s^2");
  require(std::isfinite(s.div_us), "divu", s.div_us, "finite");
  require(std::isfinite(s.gamma_dot) && s.gamma_dot >= 0.0, "gammadot", s.gamma_dot, "[0, inf) 1/s");
  require(std::isfinite(p.d) && p.d > 0.0, "d", p.d, "(0, inf) m");
  require(std::isfinite(p.rho_s) && p.rho_s > 0.0, "rho_s", p.rho_s, "(0, inf) kg/m^3");
  require(std::isfinite(p.g) && p.g >= 0.0, "g", p.g, "[0, inf) m/s^2");
  require(p.e_p > 0.0 && p.e_p <= 1.0, "e_p", p.e_p, "(0, 1]");
  require(std::isfinite(p.mu_p) && p.mu_p >= 0.0, "mu_p", p.mu_p, "[0, inf)");
  require(std::isfinite(p.hamaker) && p.hamaker >= 0.0, "A", p.hamaker, "[0, inf) J");
  require(std::isfinite(p.s_min) && p.s_min > 0.0, "s_min", p.s_min, "(0, inf) m");
  require(p.phi_c > 0.0 && p.phi_c < 1.0, "phi_c", p.phi_c, "(0, 1)");
  require(p.jamming_margin > 0.0 && p.jamming_margin < p.phi_c, "jamming_margin", p.jamming_margin, "(0, phi_c)");
  require(p.phi_a >= 0.0 && p.phi_a < p.phi_c, "phi_a", p.phi_a, "[0, phi_c)");
}

std::vector<Quantity> evaluate_all(const State& s, const Parameters& p) {
  validate(s, p);
  const NonCohesiveClosures n = evaluate_non_cohesive(s, p);
  const CohesiveClosures c = evaluate_cohesive(s, p);
  return {
      {"g0", n.g0, "-", "eq. (3.6)"},
      {"eta", eta(p), "-", "Table 2"},
      {"e_eff", effective_restitution(p), "-", "eq. (3.16)"},
      {"H", pressure_factor(s.phi, p), "-", "eq. (3.5)"},
      {"p", n.p, "Pa", "eq. (3.4)"},
      {"mu_b", n.mu_b, "Pa s", "eq. (3.8)"},
      {"mu_s_g", n.mu_s_g, "Pa s", "eq. (3.11)-(3.12)"},
      {"mu_s_c", n.mu_s_c, "Pa s", "eq. (3.10)"},
      {"mu_s", n.mu_s, "Pa s", "eq. (3.13)"},
      {"J_0", n.J_0, "W/m^3", "eq. (3.15)"},
      {"J_u", n.J_u, "J/m^3", "eq. (3.19)"},
      {"J_coll_g", n.J_coll_g, "W/m^3", "eq. (3.21)-(3.22)"},
      {"J_coll_c", n.J_coll_c, "W/m^3", "eq. (3.24), floored at 0"},
      {"J_coll", n.J_coll, "W/m^3", "eq. (3.23)"},
      {"production", production(s.phi, s.T, s.div_us, s.gamma_dot, p), "W/m^3", "-sigma:grad u_s, Table 2 stress"},
      {"F_coh_max", cohesive_force_max(p), "N", "eq. (3.25)"},
      {"p_coh", c.p, "Pa", "eq. (3.28)"},
      {"f_phi", yield_stress_factor(s.phi, p), "-", "eq. (3.31)"},
      {"tau_y", c.tau_y, "Pa", "eq. (3.31)"},
      {"x", c.x, "-", "x = alpha_w rho_s T / tau_y, §3.2.2"},
      {"W_over_x", c.W_over_x, "-", "W(x)/x, eq. (3.29)"},
      {"shear_stress_coh", c.shear_stress, "Pa", "mu_s^* gammadot + tau_y W(x)/x, eq. (3.29)"},
      {"mu_s_coh", cohesive_shear_viscosity(s.phi, s.T, s.gamma_dot, p), "Pa s", "eq. (3.32)"},
      {"e_coh", c.e_coh, "-", "eq. (3.33)"},
      {"J_coll_coh", dissipation(s.phi, s.T, s.div_us, c.e_coh, p), "W/m^3", "min(J_coll,g, J_coll,c)(e_coh)"},
      {"dissipation_coh", c.dissipation, "W/m^3",
       p.cohesive_pte_form == CohesivePteForm::table2 ? "Table 2 PTE balance" : "eq. (3.34) PTE balance"},
      {"production_coh", cohesive_production(s.phi, s.T, s.div_us, s.gamma_dot, p), "W/m^3",
       "-sigma:grad u_s, cohesive stress"},
      {"p_lun", lun1984::pressure(s.phi, s.T, p), "Pa", "Lun et al. (1984)"},
      {"mu_b_lun", lun1984::bulk_viscosity(s.phi, s.T, p), "Pa s", "Lun et al. (1984), eq. (3.7)"},
      {"mu_s_lun", lun1984::shear_viscosity(s.phi, s.T, p), "Pa s", "Lun et al. (1984)"},
  };
}

}  // namespace cgcm::closures
