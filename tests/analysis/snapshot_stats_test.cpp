// snapshot_stats: the domain statistics of one snapshot's cell fields, against values worked
// out by hand on a 2 x 2 x 3 mesh (4 cells per horizontal layer, 3 layers along z).
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "figures/analysis/analyze.hpp"
#include "figures/analysis/cell_fields.hpp"

namespace {

using cgcm::analysis::CellFields;
using cgcm::analysis::snapshot_stats;

CellFields fields(const std::array<double, 12>& phi) {
  CellFields f;
  f.n_cells = phi.size();
  f.phi.assign(phi.begin(), phi.end());
  f.count.assign(phi.size(), 0.0);
  f.mass.assign(phi.size(), 0.0);
  f.T.assign(phi.size(), 0.0);
  f.Z.assign(phi.size(), 0.0);
  f.u_slip.assign(phi.size(), 0.0);
  return f;
}

constexpr std::array<std::size_t, 3> kMesh{2, 2, 3};

// The statistics of one analysed snapshot with these cell phi (run 0, t = 0).
cgcm::analysis::SnapshotStats stats(const std::array<double, 12>& phi, const std::array<std::size_t, 3>& mesh = kMesh) {
  return snapshot_stats(fields(phi), mesh, 0, 0.0, true);
}

// A plug filling the middle layer: layer means 0.1, 0.6, 0.2 (mean 0.3). Cell variance:
// (4 (0.1-0.3)^2 + 4 (0.6-0.3)^2 + 4 (0.2-0.3)^2) / 12 = 0.14 / 3; between the layers the
// same, since every layer is uniform: the share is 1.
TEST(SnapshotStats, APlugSpanningTheCrossSectionPutsAllOfTheVarianceBetweenLayers) {
  const auto st = stats({0.1, 0.1, 0.1, 0.1, 0.6, 0.6, 0.6, 0.6, 0.2, 0.2, 0.2, 0.2});
  EXPECT_NEAR(st.phi_mean, 0.3, 1e-15);
  EXPECT_NEAR(st.phi_std, std::sqrt(0.14 / 3.0), 1e-15);
  EXPECT_NEAR(st.phi_layer_max, 0.6, 1e-15);
  EXPECT_NEAR(st.layer_share, 1.0, 1e-13);
}

// A cluster of one cell per layer: every layer has the mean 0.3 (cells 0.6, 0.2, 0.2, 0.2),
// so nothing lies between the layers.
TEST(SnapshotStats, ClustersNarrowerThanTheBoxLeaveEveryLayerAtTheMean) {
  const auto st = stats({0.6, 0.2, 0.2, 0.2, 0.2, 0.6, 0.2, 0.2, 0.2, 0.2, 0.6, 0.2});
  EXPECT_NEAR(st.phi_mean, 0.3, 1e-15);
  EXPECT_NEAR(st.phi_layer_max, 0.3, 1e-15);
  EXPECT_NEAR(st.layer_share, 0.0, 1e-13);
}

// Layer means 0.2, 0.3, 0.4, each layer's cells 0.1 either side of its mean: the cell
// variance is the within-layer 0.01 plus the between-layer (0.01 + 0 + 0.01) / 3, so the
// share is (0.02 / 3) / (0.01 + 0.02 / 3) = 0.4.
TEST(SnapshotStats, TheShareIsTheBetweenLayerPartOfTheCellVariance) {
  const auto st = stats({0.1, 0.3, 0.1, 0.3, 0.2, 0.4, 0.2, 0.4, 0.3, 0.5, 0.3, 0.5});
  EXPECT_NEAR(st.phi_layer_max, 0.4, 1e-15);
  EXPECT_NEAR(st.layer_share, 0.4, 1e-13);
}

// A mesh that does not match the fields (no layers to form): NaN, not a wrong number.
TEST(SnapshotStats, AMeshOfAnotherSizeGivesNoLayerStatistics) {
  const auto st = stats({0.1, 0.1, 0.1, 0.1, 0.6, 0.6, 0.6, 0.6, 0.2, 0.2, 0.2, 0.2}, {2, 2, 2});
  EXPECT_TRUE(std::isnan(st.phi_layer_max));
  EXPECT_TRUE(std::isnan(st.layer_share));
}

}  // namespace
