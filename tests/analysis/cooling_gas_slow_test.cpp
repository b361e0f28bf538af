// Homogeneous cooling granular gas (no gas phase, no gravity), phi = 0.3: the binned
// pressure p = (1/3) tr sigma (kinetic + collisional virial) against the kinetic-theory
// equation of state p = rho_s H(phi) T, H = phi (1 + 4 eta phi g0) (eqs. 3.4-3.6).
#include <gtest/gtest.h>

#include <cstdlib>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "closures/kinetic_theory.hpp"
#include "figures/analysis/analyze.hpp"

using namespace cgcm::analysis;
namespace fs = std::filesystem;

TEST(CoolingGasSlow, PressureFollowsKineticTheory) {
  const fs::path out = fs::path(CGCM_TEST_OUT) / "cooling_gas_run";
  fs::remove_all(out);
  const std::string cmd = std::string("'") + CGCM_EXE + "' run '" + CGCM_SCENE_DIR +
                          "/granular_gas_phi0.3.toml' --out '" + out.string() +
                          "' --set 'domain.size=[30, 30, 30]' --set run.duration=2e-2 "
                          "--set run.snapshot_interval=5e-4 --quiet";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  AnalysisOptions opt;
  const AnalysisResult r = analyze_runs({out}, opt);
  ASSERT_GE(r.n_snapshots, 15u);
  cgcm::closures::Parameters par;  // e_p = 0.9, phi_c = 0.61, alpha_g0 = 0.58 (Table 2)
  // Per phi bin: the (phi, T) bins' p / (rho_s T H(phi)) combined over T (p is linear in T,
  // eq. 3.4), count-weighted, se_comb = sqrt(sum (n_b / N)^2 se_b^2).
  // Tolerance 0.15: the soft frictional spheres (mu_p = 0.5) lose more energy per collision
  // than e_p says; with e_eff of eq. (3.16) in eta, H is 5-7 % lower over 0.24-0.36, plus
  // 2-3 standard errors (0.035-0.063 with 40 snapshots). The ideal-gas equation of state
  // (H = phi, no collisional transfer) must fail the same check (ratios 3-5).
  std::map<std::size_t, std::array<double, 4>> per_phi;  // sum n R, sum n^2 se^2, N, sum n R_ideal
  for (const ShearPoint& s : r.shear) {
    if (s.n_snapshots < 2) continue;
    const double H = cgcm::closures::pressure_factor(s.phi, par);
    const double n = static_cast<double>(s.count);
    auto& a = per_phi[s.i_phi];
    a[0] += n * s.p_over_rho_T.value / H;
    a[1] += n * n * (s.p_over_rho_T.se / H) * (s.p_over_rho_T.se / H);
    a[2] += n;
    a[3] += n * s.p_over_rho_T.value / s.phi;
  }
  std::size_t checked = 0;
  for (const auto& [i_phi, a] : per_phi) {
    const double lo = r.phi_T.axes[0].lower(i_phi), hi = r.phi_T.axes[0].upper(i_phi);
    if (lo < 0.24 - 1e-9 || hi > 0.36 + 1e-9) continue;
    const double R = a[0] / a[2], se = std::sqrt(a[1]) / a[2];
    std::printf("phi in [%.2f, %.2f): p/(rho_s T H) = %.3f +- %.3f (%g samples)\n", lo, hi, R, se, a[2]);
    EXPECT_NEAR(R, 1.0, 0.15);
    EXPECT_GT(std::abs(a[3] / a[2] - 1.0), 0.15) << "the ideal-gas p = rho_s phi T passes: the check cannot fail";
    ++checked;
  }
  EXPECT_GE(checked, 3u);
}
