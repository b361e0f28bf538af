#include "figures/analysis/binning.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace cgcm::analysis {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

struct QInfo {
  std::string_view name, unit;
};
constexpr std::array<QInfo, n_quantities> info{{{"phi", "1"},
                                                 {"T", "m^2/s^2"},
                                                 {"div_u_s", "1/s"},
                                                 {"u_slip", "m/s"},
                                                 {"rho_s", "kg/m^3"},
                                                 {"p", "Pa"},
                                                 {"p_kin", "Pa"},
                                                 {"rho_s_phi_T", "Pa"},
                                                 {"sigma_xx", "Pa"},
                                                 {"sigma_yy", "Pa"},
                                                 {"sigma_zz", "Pa"},
                                                 {"production", "W/m^3"},
                                                 {"gamma_dot", "1/s"},
                                                 {"tau_2S", "Pa/s"},
                                                 {"2S_2S", "1/s^2"},
                                                 {"mu_s_cell", "Pa s"},
                                                 {"tau_s", "Pa"},
                                                 {"tau_s_kin", "Pa"},
                                                 {"tau_s_gap", "Pa"},
                                                 {"gas_work", "W/m^3"},
                                                 {"Z", "1"}}};
}  // namespace

std::string_view quantity_name(Q q) noexcept { return info[static_cast<std::size_t>(q)].name; }
std::string_view quantity_unit(Q q) noexcept { return info[static_cast<std::size_t>(q)].unit; }

void append_samples(const CellFields& f, std::size_t snapshot, std::vector<Sample>& out, std::size_t* skipped) {
  std::size_t skip = 0;
  for (std::size_t c = 0; c < f.n_cells; ++c) {
    if (!(f.count[c] > 0.0) || f.gradient_valid[c] == 0) {
      ++skip;
      continue;
    }
    Sample s;
    s.snapshot = snapshot;
    auto set = [&s](Q k, double v) { s.q[static_cast<std::size_t>(k)] = v; };
    set(Q::phi, f.phi[c]);
    set(Q::T, f.T[c]);
    set(Q::div_u, f.div_u[c]);
    set(Q::u_slip, f.u_slip[c]);
    set(Q::rho_s, f.rho_s[c]);
    set(Q::p, third_trace(f.sigma[c]));
    set(Q::p_kin, third_trace(f.sigma_kin[c]));
    set(Q::rho_phi_T, f.rho_s[c] * f.phi[c] * f.T[c]);
    set(Q::sigma_xx, f.sigma[c](0, 0));
    set(Q::sigma_yy, f.sigma[c](1, 1));
    set(Q::sigma_zz, f.sigma[c](2, 2));
    set(Q::production, f.production[c]);
    set(Q::gamma_dot, f.gamma_dot[c]);
    set(Q::mu_s_num, f.mu_s_num[c]);
    set(Q::mu_s_den, f.mu_s_den[c]);
    set(Q::mu_s, f.mu_s[c]);
    set(Q::tau_s, f.tau_s[c]);
    set(Q::tau_s_kin, f.tau_s_kin[c]);
    set(Q::tau_s_gap, f.tau_s_gap[c]);
    set(Q::gas_work, f.gas_work[c]);
    set(Q::Z, f.Z[c]);
    out.push_back(s);
  }
  if (skipped != nullptr) *skipped += skip;
}

long Axis::bin_of(double v) const noexcept {
  if (!std::isfinite(v)) return -1;
  double t;
  if (log) {
    if (!(v > 0.0)) return -1;
    t = (std::log(v) - std::log(lo)) / (std::log(hi) - std::log(lo));
  } else {
    t = (v - lo) / (hi - lo);
  }
  if (!(t >= 0.0) || !(t < 1.0)) return -1;
  const auto b = static_cast<long>(t * static_cast<double>(n));
  return b < static_cast<long>(n) ? b : static_cast<long>(n) - 1;
}

double Axis::lower(std::size_t b) const noexcept {
  const double t = static_cast<double>(b) / static_cast<double>(n);
  return log ? std::exp(std::log(lo) + t * (std::log(hi) - std::log(lo))) : lo + t * (hi - lo);
}
double Axis::upper(std::size_t b) const noexcept { return lower(b + 1); }

Stat mean_and_se(std::span<const double> values) {
  Stat s;
  const auto n = static_cast<double>(values.size());
  if (values.empty()) return {nan, nan, nan};
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / n;
  s.pooled = s.mean;
  if (values.size() < 2) {
    s.se = nan;
    return s;
  }
  double ss = 0.0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  s.se = std::sqrt(ss / (n - 1.0)) / std::sqrt(n);
  return s;
}

BinTable bin_samples(std::span<const Sample> samples, std::span<const Axis> axes, std::size_t min_count) {
  if (axes.empty()) throw std::invalid_argument("bin_samples: no axes");
  for (const Axis& a : axes) {
    if (a.n == 0 || !(a.hi > a.lo) || (a.log && !(a.lo > 0.0))) {
      throw std::invalid_argument("bin_samples: bad axis for " + std::string(quantity_name(a.q)));
    }
  }
  BinTable table;
  table.axes.assign(axes.begin(), axes.end());
  table.min_count = min_count;
  struct Acc {
    std::size_t n = 0;
    std::array<double, n_quantities> sum{};
  };
  // bin index -> snapshot -> sums (ordered maps: deterministic output order)
  std::map<std::vector<std::size_t>, std::map<std::size_t, Acc>> acc;
  std::vector<std::size_t> key(axes.size());
  for (const Sample& s : samples) {
    bool inside = true;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const long b = axes[a].bin_of(s[axes[a].q]);
      if (b < 0) {
        inside = false;
        break;
      }
      key[a] = static_cast<std::size_t>(b);
    }
    if (!inside) {
      ++table.samples_outside;
      continue;
    }
    Acc& a = acc[key][s.snapshot];
    ++a.n;
    for (std::size_t k = 0; k < n_quantities; ++k) a.sum[k] += s.q[k];
  }
  std::vector<double> means;
  for (const auto& [index, per_snapshot] : acc) {
    Bin bin;
    bin.index = index;
    bin.n_snapshots = per_snapshot.size();
    for (const auto& [snap, a] : per_snapshot) {
      bin.snapshot_ids.push_back(snap);
      bin.count += a.n;
      std::array<double, n_quantities> m{};
      for (std::size_t k = 0; k < n_quantities; ++k) m[k] = a.sum[k] / static_cast<double>(a.n);
      bin.snapshot_means.push_back(m);
      bin.snapshot_counts.push_back(a.n);
    }
    for (std::size_t k = 0; k < n_quantities; ++k) {
      means.clear();
      double pooled = 0.0;
      for (std::size_t s = 0; s < bin.snapshot_means.size(); ++s) {
        means.push_back(bin.snapshot_means[s][k]);
        pooled += static_cast<double>(bin.snapshot_counts[s]) * bin.snapshot_means[s][k];
      }
      bin.stat[k] = mean_and_se(means);
      bin.stat[k].pooled = pooled / static_cast<double>(bin.count);
    }
    (bin.count >= min_count ? table.bins : table.dropped).push_back(std::move(bin));
  }
  return table;
}

}  // namespace cgcm::analysis
