// `cgcm info SCENE`: counts, time step and cost follow from the scene by hand formulas.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solver/app/scene_info.hpp"
#include "solver/scene/scene_reader.hpp"

namespace {

TEST(SceneInfo, CountsTimeStepAndCost) {
  const auto s = cgcm::scene::read_scene(CGCM_SOURCE_DIR "/reproduce/scenes/dem/granular_gas_phi0.3.toml");
  const auto j = cgcm::app::scene_info_json(s);
  // 20^3 d^3 box at phi = 0.3: N = 0.3 * 8000 / (pi/6)
  EXPECT_EQ(j["particles"]["count_estimate"].get<double>(), std::round(0.3 * 8000.0 / (std::numbers::pi / 6.0)));
  const double dt = j["time_step"]["dt"].get<double>();
  EXPECT_DOUBLE_EQ(dt, 0.5 * j["time_step"]["stability_limit"].get<double>());  // safety = 0.5
  // Hertz contact time of two equal spheres at 1 m/s: 2.87 (m*^2 / (r* Y*^2 v))^{1/5}
  const double m = 1500.0 * std::numbers::pi / 6.0 * std::pow(75e-6, 3);
  const double y_eff = 1e6 / (2.0 * (1.0 - 0.42 * 0.42));
  const double tc = 2.8683 * std::pow((0.5 * m) * (0.5 * m) / (0.25 * 75e-6 * y_eff * y_eff * 1.0), 0.2);
  EXPECT_NEAR(j["time_step"]["hertz_contact_time"].get<double>() / tc, 1.0, 1e-12);
  EXPECT_EQ(j["run"]["steps"].get<double>(), std::ceil(2e-3 / dt));
  EXPECT_EQ(j["run"]["snapshots"].get<double>(), 4.0);
  EXPECT_NEAR(j["run"]["particle_steps"].get<double>(),
              j["particles"]["count_estimate"].get<double>() * j["run"]["steps"].get<double>(), 1.0);
  EXPECT_FALSE(j.contains("gas"));
}

TEST(SceneInfo, PaperSceneHasTable1Quantities) {
  const auto s = cgcm::scene::read_scene(CGCM_SOURCE_DIR "/reproduce/scenes/paper/d75_A1e-18_phi0.3.toml");
  const auto j = cgcm::app::scene_info_json(s);
  EXPECT_NEAR(j["characteristic"]["Fr_p"].get<double>(), 65.0, 0.5);
  EXPECT_NEAR(j["characteristic"]["Bo"].get<double>(), 961.4, 0.1);
  EXPECT_EQ(j["gas"]["cell_count"].get<long long>(), 80LL * 80 * 320);
  EXPECT_NEAR(j["modified_cohesion"]["s_min_S"].get<double>(), 1.641e-7, 0.0005e-7);
  EXPECT_NEAR(j["run"]["duration_tau_st"].get<double>(), 30.0, 1e-9);
}

// The gas CFL at v_t = v_t n dt / h: the Fr_p = 799 scene at the default 25 DEM steps per gas
// step (0.26, the gas step its workstation run diverged with) is warned about with an interval
// that halves the threshold; at its committed 7 it is not.
TEST(SceneInfo, GasCflAtTerminalVelocityIsWarnedAbove) {
  const char* const f = CGCM_SOURCE_DIR "/reproduce/scenes/workstation/d300_g9.81_phi0.1.toml";
  const auto at25 = cgcm::app::scene_info_json(cgcm::scene::read_scene(f, {"gas.coupling_interval=25"}));
  const double cfl = at25["gas"]["cfl_at_v_t"].get<double>();
  EXPECT_NEAR(cfl, at25["characteristic"]["v_t"].get<double>() * 25 * at25["time_step"]["dt"].get<double>() / (3 * 300e-6),
              1e-12 * cfl);
  EXPECT_NEAR(cfl, 0.256, 0.001);
  ASSERT_TRUE(at25.contains("warnings"));
  EXPECT_NE(at25["warnings"].dump().find("coupling_interval = 7"), std::string::npos) << at25["warnings"].dump();
  const auto committed = cgcm::app::scene_info_json(cgcm::scene::read_scene(f));
  EXPECT_LT(committed["gas"]["cfl_at_v_t"].get<double>(), 0.5 * 0.15 + 1e-12);
  EXPECT_FALSE(committed.contains("warnings")) << committed["warnings"].dump();
}

}  // namespace
