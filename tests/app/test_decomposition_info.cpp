// cgcm info SCENE --ranks N (decomposition_info.hpp): the grid holds the ranks, the cut
// planes fall on gas cell faces, per-rank counts add up to the scene's, and a rank count
// whose subdomains are narrower than the ghost range is reported, not accepted.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/app/decomposition_info.hpp"
#include "solver/scene/scene_reader.hpp"

namespace {

const char* const kWorkstation = CGCM_SOURCE_DIR "/reproduce/scenes/workstation/d75_g2.45_phi0.3.toml";

TEST(DecompositionInfo, GridHoldsTheRanksAndCountsAddUp) {
  const auto s = cgcm::scene::read_scene(kWorkstation);
  const auto cells = cgcm::scene::gas_cells(s);
  for (const int n : {1, 2, 4, 16}) {
    const auto j = cgcm::app::decomposition_json(s, n);
    ASSERT_FALSE(j.contains("error")) << j.dump();
    const auto g = j["grid"].get<std::array<int, 3>>();
    EXPECT_EQ(g[0] * g[1] * g[2], n);
    const double volume = s.domain.size[0] * s.domain.size[1] * s.domain.size[2];
    const double vp = M_PI * std::pow(s.material.d, 3) / 6.0;
    EXPECT_NEAR(j["per_rank"]["particles_mean"].get<double>() * n, s.initial.phi * volume / vp, 1e-6 * volume / vp);
    // blocks of whole cells: the largest block times the grid covers every cell
    const auto bc = j["per_rank"]["gas_cells"].get<std::array<int, 3>>();
    for (int d = 0; d < 3; ++d) EXPECT_GE(bc[d] * g[d], cells[d]);
    if (n == 1) {
      EXPECT_EQ(j["per_rank"]["ghosts_from_other_ranks"].get<double>(), 0.0);
      EXPECT_EQ(j["per_rank"]["messages_per_step"].get<int>(), 0);
    } else {
      EXPECT_GT(j["per_rank"]["bytes_per_step"].get<double>(), 0.0);
    }
  }
  EXPECT_NE(cgcm::app::decomposition_text(cgcm::app::decomposition_json(s, 4)).find("1 x 1 x 4"), std::string::npos);
}

TEST(DecompositionInfo, TooManyRanksForTheGhostRangeIsReported) {
  const auto s = cgcm::scene::read_scene(kWorkstation);
  // 32 gas cells of 3 d along z: 32 ranks along z would make 3 d slabs (enough); 8 x 8 x 32
  // cells hold at most 2048 ranks, and a prime count larger than 32 cannot fit at all
  const auto j = cgcm::app::decomposition_json(s, 37);
  ASSERT_TRUE(j.contains("error"));
  EXPECT_NE(cgcm::app::decomposition_text(j).find("not possible"), std::string::npos);
  EXPECT_THROW((void)cgcm::app::decomposition_json(s, 0), std::invalid_argument);
  // a DEM box of 20 d over 20^3 ranks: 1 d subdomains, below the 1.3 d ghost range
  const auto dem = cgcm::scene::read_scene(CGCM_SOURCE_DIR "/reproduce/scenes/dem/granular_gas_phi0.3.toml");
  const auto k = cgcm::app::decomposition_json(dem, 8000);
  ASSERT_TRUE(k.contains("error"));
  EXPECT_NE(k["error"].get<std::string>().find("use at most 15 processes along x"), std::string::npos) << k.dump();
}

}  // namespace
