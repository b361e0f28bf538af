#pragma once
// Binning of per-cell samples (Gu et al. 2019, section 3: "binned with phi, T and div u_s";
// appendix D: bins with fewer than ~100 samples are not used).
//
// Samples of all snapshots of all runs are pooled; every snapshot (of any run) is one
// realisation. For a bin b and a quantity q, with n_s the samples of snapshot s in b:
//   m_s   = (1/n_s) sum_{cells of s in b} q                     (snapshot mean)
//   mean  = (1/n) sum_s m_s over the n snapshots with n_s > 0    (the bin value)
//   se    = sqrt( sum_s (m_s - mean)^2 / (n - 1) ) / sqrt(n)      (snapshot-to-snapshot; NaN if n < 2)
//   pooled = sum_s n_s m_s / sum_s n_s                           (count-weighted, for reference)
// Bins with count = sum_s n_s below min_count are dropped and listed in BinTable::dropped.
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "figures/analysis/cell_fields.hpp"

namespace cgcm::analysis {

// The per-cell quantities carried by a sample (names and units: quantity_name/unit).
enum class Q : std::size_t {
  phi,         // 1
  T,           // m^2/s^2
  div_u,       // 1/s
  u_slip,      // m/s
  rho_s,       // kg/m^3
  p,           // Pa, (1/3) tr sigma
  p_kin,       // Pa, (1/3) tr sigma_kin
  rho_phi_T,   // Pa, rho_s phi T (kinetic pressure; = p_kin identically)
  sigma_xx,    // Pa
  sigma_yy,    // Pa
  sigma_zz,    // Pa
  production,  // W/m^3, -sigma : grad u_s
  gamma_dot,   // 1/s
  mu_s_num,    // Pa/s, tau : (2S)
  mu_s_den,    // 1/s^2, (2S) : (2S)
  mu_s,        // Pa s, per-cell eq. (3.9)
  tau_s,       // Pa, per-cell shear stress mu_s,c gamma_dot_c = tau:(2S) / (2 gamma_dot)
  tau_s_kin,   // Pa, its kinetic part (sigma_kin)
  tau_s_gap,   // Pa, its part from pairs not in contact (cohesion across a gap)
  gas_work,    // W/m^3, Phi_g,c: the gas's work on the fluctuations (cell_fields.hpp)
  Z,           // 1
  count        // number of quantities
};
inline constexpr std::size_t n_quantities = static_cast<std::size_t>(Q::count);
[[nodiscard]] std::string_view quantity_name(Q q) noexcept;
[[nodiscard]] std::string_view quantity_unit(Q q) noexcept;

struct Sample {
  std::size_t snapshot = 0;  // global realisation index (pooled over runs)
  std::array<double, n_quantities> q{};
  [[nodiscard]] double operator[](Q k) const noexcept { return q[static_cast<std::size_t>(k)]; }
};

// Samples of the cells with particles and a valid gradient (cell_fields.hpp); returns the
// number of cells left out (empty or without a valid gradient) through `skipped`.
void append_samples(const CellFields& f, std::size_t snapshot, std::vector<Sample>& out, std::size_t* skipped = nullptr);

// A binning axis over quantity q: n bins, uniform in q on [lo, hi) or, with log, uniform in
// ln q (lo > 0). Values outside, and NaN, belong to no bin.
struct Axis {
  Q q = Q::phi;
  double lo = 0.0, hi = 1.0;
  std::size_t n = 1;
  bool log = false;
  [[nodiscard]] long bin_of(double v) const noexcept;  // -1 outside
  [[nodiscard]] double lower(std::size_t b) const noexcept;
  [[nodiscard]] double upper(std::size_t b) const noexcept;
};

struct Stat {
  double mean = 0.0, se = 0.0, pooled = 0.0;
};

struct Bin {
  std::vector<std::size_t> index;  // one bin index per axis
  std::size_t count = 0;           // samples pooled over snapshots
  std::size_t n_snapshots = 0;     // snapshots contributing
  std::array<Stat, n_quantities> stat{};
  // Per contributing snapshot: its mean of every quantity (for derived statistics with the
  // same snapshot-to-snapshot error, e.g. the ratio estimate of mu_s).
  std::vector<std::array<double, n_quantities>> snapshot_means;
  std::vector<std::size_t> snapshot_counts;
  // The realisation index (Sample::snapshot) of each entry above, ascending. A bin built by
  // hand may leave it empty: its entries are then snapshots 0, 1, 2, ... (snapshot_id).
  std::vector<std::size_t> snapshot_ids;
  [[nodiscard]] std::size_t snapshot_id(std::size_t k) const noexcept {
    return snapshot_ids.size() == snapshot_means.size() ? snapshot_ids[k] : k;
  }
  [[nodiscard]] const Stat& operator[](Q k) const noexcept { return stat[static_cast<std::size_t>(k)]; }
};

struct BinTable {
  std::vector<Axis> axes;
  std::size_t min_count = 100;
  std::vector<Bin> bins;     // count >= min_count, ordered by index (first axis slowest)
  std::vector<Bin> dropped;  // 0 < count < min_count
  std::size_t samples_outside = 0;  // samples in no bin (outside an axis or NaN)
};

[[nodiscard]] BinTable bin_samples(std::span<const Sample> samples, std::span<const Axis> axes,
                                   std::size_t min_count = 100);

// mean +- s/sqrt(n) of values (NaN se for n < 2): the estimator used for every bin value.
[[nodiscard]] Stat mean_and_se(std::span<const double> values);

}  // namespace cgcm::analysis
