#pragma once
// Extraction of the constitutive quantities from binned data, as section 3 of Gu et al.
// (2019) does it. Every value carries the snapshot-to-snapshot standard error of binning.hpp.
//
// From the triple binning (phi, T, div u_s), for each (phi, T) pair of bins:
//   p       = (1/3) tr sigma in the div-u_s bin holding 0 (lower <= 0 < upper)     (3.1.1)
//             also p / (rho_s T) and p / (rho_s phi T), from per-snapshot ratios
//   mu_b    = slope of (1/3) tr sigma against -div u_s (3.3), weighted least squares over the
//             bins with upper <= 0 (compaction, errata #13) and, separately, lower > 0
//             (dilation); the bin holding 0 belongs to neither                      (3.1.2)
//   J_0, J_u = intercept and slope of -sigma : grad u_s against div u_s over all div bins
//             of the pair (3.17)                                                     (3.1.4)
// From the double binning (phi, T):
//   mu_s    = <tau:(2S)> / <(2S):(2S)> per snapshot, then mean +- se over snapshots (the
//             ratio estimate of eq. 3.9: a least-squares fit of tau against 2S through the
//             origin); the bin mean of the per-cell ratio (3.9) is given beside it.
#include <cstddef>
#include <functional>
#include <vector>

#include "figures/analysis/binning.hpp"
#include "figures/analysis/least_squares.hpp"

namespace cgcm::analysis {

struct Estimate {
  double value = 0.0, se = 0.0;
  std::size_t count = 0, n_snapshots = 0;
};

// A statistic derived from the per-snapshot means of one bin (mean +- s/sqrt(n) over its
// snapshots), e.g. p / (rho_s T).
[[nodiscard]] Estimate derived(const Bin& bin, const std::function<double(const std::array<double, n_quantities>&)>& g);

// One snapshot's means in the bin that gives p (the div u_s bin holding 0): the values behind
// DivGroup::p and p_over_rho_T, kept so that two analyses of the same snapshots (mapping
// meshes, Fig. 20) can be compared snapshot by snapshot (pressure_per_snapshot.csv).
struct SnapshotPressure {
  std::size_t snapshot = 0;  // realisation index (Sample::snapshot)
  std::size_t count = 0;     // cells of this snapshot in the bin
  double p = 0.0;            // mean of (1/3) tr sigma [Pa]
  double rho_s_T = 0.0;      // (mean rho_s) (mean T) [Pa]: p / rho_s_T is the per-snapshot p/(rho_s T)
};

struct DivGroup {  // one (phi, T) pair of the triple binning
  std::size_t i_phi = 0, i_T = 0;
  std::size_t div_bins = 0, compaction_bins = 0, dilation_bins = 0;
  bool has_p = false;           // the bin holding div u_s = 0 passed min_count
  double phi = 0.0, T = 0.0, rho_s = 0.0;  // means in that bin (NaN without it)
  Estimate p, p_kin, rho_phi_T, p_over_rho_T, p_over_rho_phi_T;
  // Per contributing snapshot of the p bin, in snapshot order (empty without has_p):
  // p.value = mean of .p, p_over_rho_T.value = mean of .p / .rho_s_T, p.count = sum of .count.
  std::vector<SnapshotPressure> p_snapshots;
  LinearFit mu_b_compaction, mu_b_dilation;  // slope = mu_b [Pa s]
  LinearFit J;                               // intercept = J_0 [W/m^3], slope = J_u [Pa]
};
// table.axes must be (phi, T, div_u) in this order. Throws std::invalid_argument otherwise.
[[nodiscard]] std::vector<DivGroup> extract_div_groups(const BinTable& table);

struct ShearPoint {  // one bin of the (phi, T) binning
  std::size_t i_phi = 0, i_T = 0;
  std::size_t count = 0, n_snapshots = 0;
  double phi = 0.0, T = 0.0, rho_s = 0.0, gamma_dot = 0.0;
  Estimate mu_s, mu_s_cell, p, production, p_over_rho_T;
  Estimate tau_s;  // bin mean of the per-cell shear stress mu_s,c gamma_dot_c [Pa]
  Estimate tau_s_kin, tau_s_gap;  // its kinetic part and its part from pairs not in contact
  Estimate gas_work;  // Phi_g,c [W/m^3], the gas's work on the fluctuations (cell_fields.hpp)
};
// table.axes must start with (phi, T).
[[nodiscard]] std::vector<ShearPoint> extract_shear(const BinTable& table);

}  // namespace cgcm::analysis
