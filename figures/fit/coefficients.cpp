#include "figures/fit/coefficients.hpp"

#include <stdexcept>
#include <string>

namespace cgcm::fit {

const std::vector<Coefficient>& table2_coefficients() {
  using P = closures::Parameters;
  static const std::vector<Coefficient> all = {
      {"phi_c", "g0", "eq. (3.6)", &P::phi_c},
      {"alpha_g0", "g0", "eq. (3.6)", &P::alpha_g0},
      {"alpha_mub_com", "mu_b", "eq. (3.8)", &P::alpha_mub_com},
      {"alpha_mub_dil", "mu_b", "eq. (3.8)", &P::alpha_mub_dil},
      {"alpha_mus_g", "mu_s", "eq. (3.12)", &P::alpha_mus_g},
      {"alpha_0", "mu_s", "eq. (3.10)", &P::alpha_0},
      {"alpha_Jg", "J", "eq. (3.22)", &P::alpha_Jg},
      {"alpha_J0", "J", "eq. (3.15) prefactor", nullptr},
      {"alpha_Ju", "J", "eq. (3.19)", &P::alpha_Ju},
      {"alpha_coh1", "coh_pressure", "eq. (3.26)", &P::alpha_coh1},
      {"alpha_coh2", "coh_pressure", "eq. (3.27)", &P::alpha_coh2},
      {"phi_a", "coh_pressure", "eq. (3.27)", &P::phi_a},
      {"f_phi_c3", "yield", "eq. (3.31)", &P::f_phi_c3},
      {"f_phi_c2", "yield", "eq. (3.31)", &P::f_phi_c2},
      {"f_phi_c1", "yield", "eq. (3.31)", &P::f_phi_c1},
      {"f_phi_c0", "yield", "eq. (3.31)", &P::f_phi_c0},
      {"alpha_w", "yield", "section 3.2.2", &P::alpha_w},
      {"alpha_e", "e_coh", "eq. (3.33)", &P::alpha_e},
      {"alpha_coh3", "e_coh", "Table 2 (cohesive PTE)", &P::alpha_coh3}};
  return all;
}

const Coefficient& coefficient(std::string_view name) {
  for (const Coefficient& c : table2_coefficients()) {
    if (name == c.name) return c;
  }
  throw std::out_of_range("no Table 2 coefficient '" + std::string(name) + "'");
}

}  // namespace cgcm::fit
