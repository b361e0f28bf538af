// Issue 7, item 5: the homogeneous-cooling ODE of the closures (CVODE) against a DEM
// granular gas at the same phi, e_p = 0.9, mu_p (no gas, no gravity); dem_cooling.hpp has the
// set-up, the transient and the tolerance band. N = 4000 here (< 40 s); the slow executable
// (test_dem_cross_check_slow.cpp) repeats it with 8000 spheres and three seeds.
//
// High-T regime: with g = 9.81 the closures' gravitational branch takes over below
// T* = (12 sqrt(d g) / (sqrt(pi) alpha_Jg))^2 = 1.7e-5 m^2/s^2; these runs cool from ~1e-2
// to ~1e-3 (v_rms = 0.2 m/s), all on the collisional branch, so g = 0 in the ODE changes
// nothing but removes the branch.
#include <gtest/gtest.h>

#include "tests/ode/dem_cooling.hpp"

namespace cgcm::ode::test {
namespace {

constexpr std::size_t kN = 4000;

CrossCheck run_and_report(const CrossCheckCase& c) {
  const CrossCheck r = run_cross_check(c);
  print_cross_check(c, r, true);
  EXPECT_GE(r.cvode_flag, 0);
  EXPECT_EQ(r.rows.size(), static_cast<std::size_t>(c.n_samples) + 1);
  // the ODE itself decays by `decay` over the run (Haff branch, no min() switch at g = 0)
  EXPECT_NEAR(r.rows.front().T_ode / r.rows.back().T_ode, c.decay, 1e-5 * c.decay);
  return r;
}

void expect_in_band(const CrossCheck& r, double delta, double decay) {
  const Band b = ratio_band(delta, decay);
  std::printf("    band (rate tolerance %.3f): [%.4f, %.4f]\n", delta, b.lo, b.hi);
  for (const auto& row : r.rows) {
    EXPECT_GE(row.T_dem / row.T_ode, b.lo) << "t = " << row.t;
    EXPECT_LE(row.T_dem / row.T_ode, b.hi) << "t = " << row.t;
  }
}

// phi = 0.1 with the paper's parameters (Y = 1e6 Pa, g0 of eq. 3.6, e_eff of eq. 3.16):
// t_c omega_E ~ 0.05, so the band is the kinetic-theory 5 % plus 5 % for finite contacts.
TEST(OdeDemCrossCheck, DiluteFrictionless) {
  CrossCheckCase c;
  c.phi = 0.1;
  c.mu_p = 0.0;
  c.n_particles = kN;
  const auto r = run_and_report(c);
  expect_in_band(r, kinetic_rate_tolerance + r.contact_over_free, c.decay);
}

TEST(OdeDemCrossCheck, DiluteFrictional) {
  CrossCheckCase c;
  c.phi = 0.1;
  c.mu_p = 0.5;
  c.n_particles = kN;
  const auto r = run_and_report(c);
  expect_in_band(r, kinetic_rate_tolerance + r.contact_over_free, c.decay);
}

// phi = 0.3 with the paper's parameters: the closures do NOT predict the DEM. The DEM cools
// 21 % (mu_p = 0) and 15 % (mu_p = 0.5) more slowly than the ODE (T_DEM/T_ODE = 1.36 and
// 1.24 after the decade): eq. (3.6)'s g0 exceeds Carnahan-Starling by 12 % at phi = 0.3 and
// the soft contacts last ~30 % of the free time. Asserted: the DEM is slower than the ODE by more
// than the kinetic-theory band allows (a known disagreement, documented in the README; the
// two causes are separated by the next test).
TEST(OdeDemCrossCheck, ModeratePaperClosureCoolsTooFast) {
  for (double mu : {0.0, 0.5}) {
    CrossCheckCase c;
    c.phi = 0.3;
    c.mu_p = mu;
    c.n_particles = kN;
    const auto r = run_and_report(c);
    const Band b = ratio_band(kinetic_rate_tolerance, c.decay);
    std::printf("    kinetic-theory band [%.4f, %.4f]: outside (known disagreement)\n", b.lo, b.hi);
    EXPECT_GT(r.ratio_end(), b.hi) << "mu_p " << mu;
    for (std::size_t k = 1; k < r.rows.size(); ++k) EXPECT_GT(r.rows[k].T_dem, r.rows[k].T_ode) << "t = " << r.rows[k].t;
  }
}

// phi = 0.3 with short contacts (Y = 1e8 Pa, t_c omega_E ~ 0.04) and Carnahan-Starling g0
// in the ODE (alpha_g0 = 0): the J_0 closure with e_eff of eq. 3.16 then predicts the DEM's
// T(t) within the band, frictional included: e_eff does carry over to cooling at phi = 0.3.
TEST(OdeDemCrossCheck, ModerateStiffCarnahanStarling) {
  for (double mu : {0.0, 0.5}) {
    CrossCheckCase c;
    c.phi = 0.3;
    c.mu_p = mu;
    c.youngs = 1e8;
    c.alpha_g0 = 0.0;
    c.n_particles = kN;
    const auto r = run_and_report(c);
    expect_in_band(r, kinetic_rate_tolerance + r.contact_over_free, c.decay);
  }
}

}  // namespace
}  // namespace cgcm::ode::test
