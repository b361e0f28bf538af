#pragma once
// Paired per-snapshot comparison of two mapping meshes of the same run (Fig. 20, appendix C).
//
// Two cgcm-analyze analyses of one run on different meshes bin the same snapshots: their
// p/(rho_s T) share every snapshot's fluctuation (the same particles, measured correlation
// between meshes 0.16-0.75 per phi bin, issue 16), so the difference of the two bin means has
// a much smaller se than hypot(se_a, se_b). The statistic here is built from
// pressure_per_snapshot.csv (figures/analysis/README.md):
//
//   per mesh m, phi bin i, snapshot s:  r_mis = sum_T n_sT r_sT / sum_T n_sT,
//       r_sT = p_sT / (rho_s T)_sT / H(phi_T)   over the T bins of pressure.csv with phi >= phi_min
//       (count weighting over T: every cell counts once; 1/se^2 weights would favour the
//       near-zero-variance bins, issue 16)
//   d_is = r_ais - r_bis over the snapshots S_i both meshes hold (n_i = |S_i| >= 2)
//   dbar_i = mean_s d_is,  se_i = sd_s(d_is) / sqrt(n_i)
//   D = sum_i W_i dbar_i / sum_i W_i,  W_i = min(N_ai, N_bi), N_mi = sum_{s in S_i} n_mis (cells)
//   var D = sum_s e_s^2,  e_s = sum_{i: s in S_i} (W_i / sum W) (d_is - dbar_i) / sqrt(n_i (n_i - 1))
//       (the snapshot-resampling variance: equals se_i^2 for one bin, sd_s(sum_i w_i d_is)^2 / n
//       when every bin holds every snapshot, and keeps the covariance between phi bins of one
//       snapshot)
//   rho1 = sum e_s e_s' / sum e_s^2 over consecutive snapshots s, s' of one run: the lag-1
//       autocorrelation; when rho1 > 2 / sqrt(n) (beyond the ~1/sqrt(n) scatter of independent
//       snapshots) se is multiplied by sqrt((1 + rho1) / (1 - rho1)) (AR(1) variance factor).
#include <map>
#include <string>
#include <vector>

#include "figures/panels/figure.hpp"

namespace cgcm::figures {

struct SnapshotR {
  double r = nan;      // count-weighted mean over the T bins of r_sT
  double count = 0.0;  // cells (sum of n_sT)
};
struct MeshSnapshots {
  double mesh_d = nan;
  std::map<long, std::map<long, SnapshotR>> r;  // i_phi -> snapshot -> r
  std::map<long, double> time;                  // snapshot -> time [s] (NaN: unknown)
  std::map<long, long> run;                     // snapshot -> run index (-1: unknown)
};

// From a mesh's pressure.csv (the bin mean phi of each (i_phi, i_T) row: the cut phi >=
// phi_min and H(phi)) and pressure_per_snapshot.csv. Rows of the per-snapshot table without a
// pressure.csv row, or with p / rho_s_T not finite, are left out.
[[nodiscard]] MeshSnapshots mesh_snapshots(const CsvTable& pressure, const CsvTable& per_snapshot,
                                           const std::function<double(double)>& H, double phi_min, double mesh_d);

struct PhiPair {
  long i_phi = 0;
  std::size_t n = 0;  // snapshots both meshes hold
  double weight = 0.0, mean = nan, se = nan;
  double se_unpaired = nan;  // hypot of the two meshes' se over the same snapshots
  double corr = nan;         // between-mesh correlation of r over the snapshots
};
struct PairedDifference {
  double value = nan, se = nan;  // D and its se (inflated by se_factor)
  double se_unpaired = nan;      // sqrt(sum W_i^2 se_unpaired_i^2) / sum W: as if the meshes were independent
  double lag1 = nan, se_factor = 1.0;
  std::size_t n_snapshots = 0;   // distinct snapshots in some S_i
  std::vector<PhiPair> bins;     // the phi bins used (n_i >= 2)
  std::string problem;           // non-empty: the two tables do not hold the same snapshots
};
// a minus b.
[[nodiscard]] PairedDifference paired_difference(const MeshSnapshots& a, const MeshSnapshots& b);

}  // namespace cgcm::figures
