// Homogeneous cooling granular gas (no gas phase, no gravity), phi = 0.3: the binned
// pressure p = (1/3) tr sigma (kinetic + collisional virial) against the kinetic-theory
// equation of state p = rho_s H(phi) T, H = phi (1 + 4 eta phi g0) (eqs. 3.4-3.6).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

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
                          "--set run.snapshot_interval=1e-3 --quiet";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  AnalysisOptions opt;
  const AnalysisResult r = analyze_runs({out}, opt);
  ASSERT_GE(r.n_snapshots, 15u);
  cgcm::closures::Parameters par;  // e_p = 0.9, phi_c = 0.61, alpha_g0 = 0.58 (Table 2)
  std::size_t checked = 0;
  for (const ShearPoint& s : r.shear) {
    if (s.phi < 0.24 || s.phi > 0.36 || s.n_snapshots < 5) continue;
    const double ratio = s.p_over_rho_T.value / cgcm::closures::pressure_factor(s.phi, par);
    std::printf("phi = %.3f T = %.3e: p/(rho_s T H) = %.3f +- %.3f (n = %zu)\n", s.phi, s.T, ratio,
                s.p_over_rho_T.se / cgcm::closures::pressure_factor(s.phi, par), s.count);
    EXPECT_NEAR(ratio, 1.0, 0.25);
    ++checked;
  }
  EXPECT_GE(checked, 3u);
}
