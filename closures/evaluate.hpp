#pragma once
// One call that evaluates every closure of Table 2 at a state, for two-fluid codes (the
// structs) and for `cgcm closures` / scripts (the named list).

#include <string>
#include <string_view>
#include <vector>

#include "closures/parameters.hpp"

namespace cgcm::closures {

struct NonCohesiveClosures {
  double g0, p, mu_b, mu_s_g, mu_s_c, mu_s, J_0, J_u, J_coll_g, J_coll_c, J_coll;
};
struct CohesiveClosures {
  double p, tau_y, x, W_over_x, shear_stress, e_coh, dissipation;
};

// Unchecked, allocation-free: the edge rules of kinetic_theory.hpp apply (phi capped, T >= 0).
[[nodiscard]] NonCohesiveClosures evaluate_non_cohesive(const State& s, const Parameters& p) noexcept;
[[nodiscard]] CohesiveClosures evaluate_cohesive(const State& s, const Parameters& p);

// Throws std::invalid_argument / std::domain_error with a message naming the offending
// field and its allowed range: non-finite input, phi outside [0, phi_c) under
// JammingRule::reject, T < 0, d, rho_s, g < 0, e_p outside (0, 1], mu_p < 0, A < 0, ...
void validate(const State& s, const Parameters& p);

struct Quantity {
  std::string_view name;    // as in Table 2 (ASCII): "p", "mu_s_g", "J_coll", "tau_y", ...
  double value;             // SI
  std::string_view unit;    // "Pa", "Pa s", "W/m^3", "-", ...
  std::string_view source;  // "eq. (3.10)", "Table 2", ...
};

// validate(), then every quantity, named. Includes the Lun et al. (1984) references.
[[nodiscard]] std::vector<Quantity> evaluate_all(const State& s, const Parameters& p);

}  // namespace cgcm::closures
