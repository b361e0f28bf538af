// Hard cases are defined behaviour, never a silent NaN: phi >= phi_c, phi < 0, phi -> 0,
// T <= 0, gammadot = 0, e_coh^2 < 0, J_coll,c < 0. Each rule is documented at its function.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "closures/cohesive.hpp"
#include "closures/evaluate.hpp"

namespace cc = cgcm::closures;

namespace {

TEST(HardCases, PhiAtOrAboveJammingIsCappedByDefault) {
  cc::Parameters p;
  const double cap = p.phi_c - p.jamming_margin;
  for (double phi : {p.phi_c, 0.65, 0.9, 5.0}) {
    EXPECT_EQ(cc::radial_distribution(phi, p), cc::radial_distribution(cap, p));
    EXPECT_TRUE(std::isfinite(cc::pressure(phi, 1e-3, p)));
  }
  // the capped g0 is large but finite: alpha_g0 phi_c^2 / margin^{3/2} ~ 2e5
  EXPECT_GT(cc::radial_distribution(p.phi_c, p), 1e5);
  // g0 increases monotonically up to the cap
  double last = 0.0;
  for (double phi = 0.0; phi <= p.phi_c; phi += 1e-3) {
    const double g = cc::radial_distribution(phi, p);
    EXPECT_GE(g, last);
    last = g;
  }
}

TEST(HardCases, PhiAtOrAboveJammingIsAnErrorWhenAskedTo) {
  cc::Parameters p;
  p.jamming_rule = cc::JammingRule::reject;
  EXPECT_THROW((void)cc::evaluate_all({0.61, 1e-3, 0, 0}, p), std::domain_error);
  EXPECT_NO_THROW((void)cc::evaluate_all({0.6, 1e-3, 0, 0}, p));
  try {
    (void)cc::evaluate_all({0.7, 1e-3, 0, 0}, p);
  } catch (const std::domain_error& e) {
    EXPECT_NE(std::string(e.what()).find("phi_c"), std::string::npos);
  }
}

TEST(HardCases, InvalidInputIsAClearError) {
  cc::Parameters p;
  EXPECT_THROW((void)cc::evaluate_all({-0.1, 1e-3, 0, 0}, p), std::invalid_argument);
  EXPECT_THROW((void)cc::evaluate_all({0.3, -1e-3, 0, 0}, p), std::invalid_argument);
  EXPECT_THROW((void)cc::evaluate_all({0.3, std::nan(""), 0, 0}, p), std::invalid_argument);
  cc::Parameters q = p;
  q.e_p = 1.2;
  EXPECT_THROW((void)cc::evaluate_all({0.3, 1e-3, 0, 0}, q), std::invalid_argument);
  q = p;
  q.d = 0.0;
  try {
    (void)cc::evaluate_all({0.3, 1e-3, 0, 0}, q);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("d = "), std::string::npos) << e.what();
  }
}

TEST(HardCases, ZeroTemperatureGivesTheFiniteLimit) {
  cc::Parameters p;
  p.hamaker = 1e-18;
  for (double T : {0.0, -1.0}) {
    EXPECT_EQ(cc::pressure(0.3, T, p), 0.0);
    EXPECT_EQ(cc::shear_viscosity(0.3, T, p), 0.0);
    EXPECT_EQ(cc::dissipation(0.3, T, 1.0, p), 0.0);
    EXPECT_EQ(cc::cohesive_restitution(T, p), 0.0);  // captured
    EXPECT_NEAR(cc::cohesive_excess_shear_stress(0.3, T, p), cc::yield_stress(0.3, p), 1e-15);
    // cohesive pressure at T = 0 is the pure cohesion correction (negative at phi = 0.3)
    EXPECT_LT(cc::cohesive_pressure(0.3, T, p), 0.0);
  }
}

TEST(HardCases, ZeroShearRateWithYieldStress) {
  cc::Parameters p;
  p.hamaker = 1e-18;
  EXPECT_TRUE(std::isfinite(cc::cohesive_shear_stress(0.4, 1e-4, 0.0, p)));
  EXPECT_TRUE(std::isinf(cc::cohesive_shear_viscosity(0.4, 1e-4, 0.0, p)));  // documented +inf
  p.hamaker = 0.0;
  EXPECT_TRUE(std::isfinite(cc::cohesive_shear_viscosity(0.4, 1e-4, 0.0, p)));
}

TEST(HardCases, CollisionalDissipationFlooredUnderStrongDilation) {
  cc::Parameters p;
  const double phi = 0.3, T = 1e-3;
  const double div_zero = 12.0 / (std::sqrt(M_PI) * 3.0 * p.alpha_Ju) * std::sqrt(T) / p.d;  // J_0 + J_u div = 0
  EXPECT_GT(cc::dissipation_collisional(phi, T, 0.99 * div_zero, cc::effective_restitution(p), p), 0.0);
  EXPECT_EQ(cc::dissipation_collisional(phi, T, 1.01 * div_zero, cc::effective_restitution(p), p), 0.0);
}

TEST(HardCases, EveryQuantityFiniteOverAWideGrid) {
  cc::Parameters p;
  p.hamaker = 4e-18;
  for (double phi : {0.0, 1e-12, 1e-4, 0.1, 0.2, 0.3, 0.5, 0.6, 0.6099, 0.61}) {
    for (double T : {0.0, 1e-14, 1e-8, 1e-4, 1.0, 1e4}) {
      for (double div : {-1e5, -1.0, 0.0, 1.0, 1e5}) {
        for (double gd : {0.0, 1e-6, 1.0, 1e5}) {
          for (const auto& q : cc::evaluate_all({phi, T, div, gd}, p)) {
            if (q.name == "mu_s_coh" && gd == 0.0) continue;  // documented +inf at a yield stress
            if (q.name == "x") continue;                       // +inf when tau_y = 0 (phi = 0)
            EXPECT_TRUE(std::isfinite(q.value)) << q.name << " phi=" << phi << " T=" << T << " div=" << div
                                                << " gd=" << gd << " -> " << q.value;
          }
        }
      }
    }
  }
}

}  // namespace
