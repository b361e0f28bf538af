// Table 2 evaluated at three states, against a second implementation written
// independently in Python from the paper's equations (reference_values.py, which printed
// the numbers below). Parameters: d = 75 um, rho_s = 1500, e_p = 0.9, mu_p = 0.5, g = 9.81,
// A^R = 1e-18 J, s_min^R = 1e-9 m, Table 2 coefficients.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "closures/evaluate.hpp"

namespace {

using cgcm::closures::Parameters;
using cgcm::closures::State;

struct Case {
  State state;
  std::vector<std::pair<std::string, double>> expected;
};

const std::vector<Case> kCases = {
    {{0.3, 0.0001, -50.0, 100.0},
     {
       {"g0", 2.7805662645225806},
       {"p", 0.18764304937000836},
       {"mu_b", 0.0006035829196503528},
       {"mu_s_g", 0.0008303345952284509},
       {"mu_s_c", 0.00050145121981039328},
       {"mu_s", 0.00050145121981039328},
       {"J_0", 15.69639163188848},
       {"J_u", -0.18257616426828083},
       {"J_coll_g", 38.462799826782529},
       {"J_coll_c", 24.825199845302521},
       {"J_coll", 24.825199845302521},
       {"F_coh_max", 3.1249999999999997e-06},
       {"p_coh", 0.09857494901158538},
       {"tau_y", 0.36413978494623661},
       {"x", 5.7670160933116783},
       {"W_over_x", 0.24434830345354036},
       {"shear_stress_coh", 0.13912206065258928},
       {"e_coh", 0.73216948478744504},
     }},
    {{0.45, 0.01, 20.0, 10.0},
     {
       {"g0", 6.4933080155897809},
       {"p", 81.699007769945055},
       {"mu_b", 0.021142724740521424},
       {"mu_s_g", 0.43628311582152823},
       {"mu_s_c", 0.020222340866606816},
       {"mu_s", 0.020222340866606816},
       {"J_0", 82473.627952730909},
       {"J_u", -95.931084022571895},
       {"J_coll_g", 2020952.7879579116},
       {"J_coll_c", 80555.006272279468},
       {"J_coll", 80555.006272279468},
       {"F_coh_max", 3.1249999999999997e-06},
       {"p_coh", 82.099354992167278},
       {"tau_y", 0.89884765625000052},
       {"x", 233.63247213228729},
       {"W_over_x", 0.017352195181457013},
       {"shear_stress_coh", 0.21782038863571335},
       {"e_coh", 0.7326475525131555},
     }},
    {{0.05, 3e-06, 0.0, 1.0},
     {
       {"g0", 1.1406520890754877},
       {"p", 0.00027376287680797707},
       {"mu_b", 7.9418880319967499e-07},
       {"mu_s_g", 2.8385192096881555e-07},
       {"mu_s_c", 2.2707086461381225e-05},
       {"mu_s", 2.8385192096881555e-07},
       {"J_0", 0.00092939248866699198},
       {"J_u", -6.2414110225542265e-05},
       {"J_coll_g", 0.0003944580779631651},
       {"J_coll_c", 0.00092939248866699198},
       {"J_coll", 0.0003944580779631651},
       {"F_coh_max", 3.1249999999999997e-06},
       {"p_coh", -0.0038929037898586911},
       {"tau_y", 0.034194568452380954},
       {"x", 1.8423978675950605},
       {"W_over_x", 0.4425131045413736},
       {"shear_stress_coh", 0.015131828496236578},
       {"e_coh", 0.71638048526523612},
     }},
};

TEST(Table2Values, MatchIndependentPythonImplementation) {
  Parameters p;
  p.hamaker = 1e-18;
  for (const Case& c : kCases) {
    std::map<std::string, double> got;
    for (const auto& q : cgcm::closures::evaluate_all(c.state, p)) got[std::string(q.name)] = q.value;
    for (const auto& [name, value] : c.expected) {
      ASSERT_TRUE(got.count(name)) << name;
      EXPECT_NEAR(got[name], value, 1e-12 * std::abs(value))
          << name << " at phi=" << c.state.phi << " T=" << c.state.T << " divu=" << c.state.div_us;
    }
  }
}

}  // namespace
