#include "figures/analysis/mapping_mesh.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace cgcm::analysis;

TEST(MappingMesh, CellCountRoundsToFitTheBox) {
  const double d = 1e-4;
  const MappingMesh m({20 * d, 20 * d, 40 * d}, 3 * d);
  // 20/3 = 6.67 -> 7 cells of 20/7 d; 40/3 = 13.3 -> 13 cells of 40/13 d
  EXPECT_EQ(m.n()[0], 7u);
  EXPECT_EQ(m.n()[2], 13u);
  EXPECT_DOUBLE_EQ(m.spacing()[0], 20 * d / 7);
  EXPECT_DOUBLE_EQ(m.spacing()[2], 40 * d / 13);
  EXPECT_DOUBLE_EQ(m.cell_volume(), (20 * d / 7) * (20 * d / 7) * (40 * d / 13));
  // never fewer than 3 cells (central differences)
  EXPECT_EQ(MappingMesh({4 * d, 4 * d, 4 * d}, 3 * d).n()[1], 3u);
  EXPECT_THROW(MappingMesh({d, d, d}, 0.0), std::invalid_argument);
}

TEST(MappingMesh, CellOfWrapsPeriodically) {
  const MappingMesh m({3.0, 3.0, 3.0}, 1.0);
  EXPECT_EQ(m.cell_of({0.5, 0.5, 0.5}), m.index(0, 0, 0));
  EXPECT_EQ(m.cell_of({2.5, 1.5, 0.5}), m.index(2, 1, 0));
  EXPECT_EQ(m.cell_of({-0.25, 3.25, 6.5}), m.index(2, 0, 0));
  EXPECT_EQ(m.neighbour(m.index(0, 1, 2), 0, -1), m.index(2, 1, 2));
  EXPECT_EQ(m.neighbour(m.index(0, 1, 2), 2, +1), m.index(0, 1, 0));
}

TEST(MappingMesh, TrilinearWeightsByHand) {
  const MappingMesh m({3.0, 3.0, 3.0}, 1.0);
  // At a cell centre: that cell with weight 1.
  Stencil st = m.trilinear({1.5, 1.5, 1.5});
  double w_centre = 0.0, sum = 0.0;
  for (int k = 0; k < 8; ++k) {
    sum += st.weight[static_cast<std::size_t>(k)];
    if (st.cell[static_cast<std::size_t>(k)] == m.index(1, 1, 1)) w_centre += st.weight[static_cast<std::size_t>(k)];
  }
  EXPECT_NEAR(w_centre, 1.0, 1e-15);
  EXPECT_NEAR(sum, 1.0, 1e-15);
  // x = 0.25 lies between the centres of cell 2 (at 2.5, periodic image -0.5) and cell 0
  // (at 0.5): weights 1/4 and 3/4; y = 1.0 between cells 0 and 1 (1/2 each); z = 1.5 centre of 1.
  st = m.trilinear({0.25, 1.0, 1.5});
  auto weight_of = [&](std::size_t cell) {
    double w = 0.0;
    for (std::size_t k = 0; k < 8; ++k) {
      if (st.cell[k] == cell) w += st.weight[k];
    }
    return w;
  };
  EXPECT_NEAR(weight_of(m.index(2, 0, 1)), 0.25 * 0.5, 1e-15);
  EXPECT_NEAR(weight_of(m.index(0, 0, 1)), 0.75 * 0.5, 1e-15);
  EXPECT_NEAR(weight_of(m.index(2, 1, 1)), 0.25 * 0.5, 1e-15);
  EXPECT_NEAR(weight_of(m.index(0, 1, 1)), 0.75 * 0.5, 1e-15);
}

TEST(MappingMesh, DividedWeightsSumToOneAndSplitAcrossFaces) {
  const MappingMesh m({3.0, 3.0, 3.0}, 1.0);
  std::vector<CellWeight> w;
  // Well inside a cell: all 28 parts (radius <= 0.909 r) in it.
  particle_weights(m, Mapping::divided, {1.5, 1.5, 1.5}, 0.4, w);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_DOUBLE_EQ(w[0].weight, 1.0);
  // Centre on the face x = 0 (periodic): by symmetry half of the parts on each side
  // (the 4 y/z-axis parts per shell sit on the face, x = 0, and go to cell 0):
  // cell 0 gets 2 * (4 + 1 + 4) = 18 of 28 parts (x >= 0 side incl. the face), cell 2 gets 10.
  particle_weights(m, Mapping::divided, {0.0, 1.5, 1.5}, 0.4, w);
  double w0 = 0.0, w2 = 0.0;
  for (const auto& cw : w) {
    if (cw.cell == m.index(0, 1, 1)) w0 += cw.weight;
    if (cw.cell == m.index(2, 1, 1)) w2 += cw.weight;
  }
  EXPECT_NEAR(w0, 18.0 / 28.0, 1e-15);
  EXPECT_NEAR(w2, 10.0 / 28.0, 1e-15);
  // Random positions: weights always sum to 1.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 4.0);
  for (int t = 0; t < 200; ++t) {
    particle_weights(m, Mapping::divided, {u(rng), u(rng), u(rng)}, 0.45, w);
    double s = 0.0;
    for (const auto& cw : w) s += cw.weight;
    EXPECT_NEAR(s, 1.0, 1e-14);
  }
}
