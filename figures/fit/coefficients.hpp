#pragma once
// The Table 2 coefficients that `cgcm fit` re-derives: name, fit group, equation and where the
// closures hold it. Their published values are closures::Parameters' defaults (the one source
// of the published numbers); alpha_J0, the prefactor of J_0 that eq. (3.15) does not have, is
// the only one the closures lack (published 1).
#include <string_view>
#include <vector>

#include "closures/parameters.hpp"

namespace cgcm::fit {

struct Coefficient {
  const char* name;      // as in closures::Parameters ("phi_c", "alpha_mus_g", "f_phi_c3", ...)
  const char* group;     // "g0", "mu_b", "mu_s", "J", "coh_pressure", "yield", "e_coh"
  const char* equation;  // "eq. (3.6)", ...
  double closures::Parameters::*member;  // nullptr for alpha_J0
  [[nodiscard]] double published() const noexcept { return member ? closures::Parameters{}.*member : 1.0; }
};

// Every coefficient, in fit order (the order of the report and of coefficients.csv).
[[nodiscard]] const std::vector<Coefficient>& table2_coefficients();
// The coefficient called `name`; throws std::out_of_range naming it.
[[nodiscard]] const Coefficient& coefficient(std::string_view name);

}  // namespace cgcm::fit
