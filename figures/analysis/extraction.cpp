#include "figures/analysis/extraction.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

namespace cgcm::analysis {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t qi(Q k) { return static_cast<std::size_t>(k); }

Estimate from_stat(const Bin& b, Q k) { return {b[k].mean, b[k].se, b.count, b.n_snapshots}; }
}  // namespace

Estimate derived(const Bin& bin, const std::function<double(const std::array<double, n_quantities>&)>& g) {
  std::vector<double> v;
  v.reserve(bin.snapshot_means.size());
  for (const auto& m : bin.snapshot_means) v.push_back(g(m));
  const Stat s = mean_and_se(v);
  return {s.mean, s.se, bin.count, bin.n_snapshots};
}

std::vector<DivGroup> extract_div_groups(const BinTable& table) {
  if (table.axes.size() != 3 || table.axes[0].q != Q::phi || table.axes[1].q != Q::T ||
      table.axes[2].q != Q::div_u) {
    throw std::invalid_argument("extract_div_groups: the axes must be (phi, T, div_u_s)");
  }
  const Axis& div = table.axes[2];
  std::map<std::pair<std::size_t, std::size_t>, std::vector<const Bin*>> groups;
  for (const Bin& b : table.bins) groups[{b.index[0], b.index[1]}].push_back(&b);

  std::vector<DivGroup> out;
  for (const auto& [key, bins] : groups) {
    DivGroup g;
    g.i_phi = key.first;
    g.i_T = key.second;
    g.div_bins = bins.size();
    g.phi = g.T = g.rho_s = nan;
    std::vector<double> xc, yc, sc, xd, yd, sd, xj, yj, sj;
    for (const Bin* b : bins) {
      const double lo = div.lower(b->index[2]), hi = div.upper(b->index[2]);
      const double dm = (*b)[Q::div_u].mean;
      xj.push_back(dm);
      yj.push_back((*b)[Q::production].mean);
      sj.push_back((*b)[Q::production].se);
      if (lo <= 0.0 && 0.0 < hi) {  // the bin holding div u_s = 0
        g.has_p = true;
        g.phi = (*b)[Q::phi].mean;
        g.T = (*b)[Q::T].mean;
        g.rho_s = (*b)[Q::rho_s].mean;
        g.p = from_stat(*b, Q::p);
        g.p_kin = from_stat(*b, Q::p_kin);
        g.rho_phi_T = from_stat(*b, Q::rho_phi_T);
        g.p_over_rho_T = derived(*b, [](const auto& m) { return m[qi(Q::p)] / (m[qi(Q::rho_s)] * m[qi(Q::T)]); });
        g.p_over_rho_phi_T = derived(*b, [](const auto& m) { return m[qi(Q::p)] / m[qi(Q::rho_phi_T)]; });
        for (std::size_t k = 0; k < b->snapshot_means.size(); ++k) {
          const auto& m = b->snapshot_means[k];
          const std::size_t n = k < b->snapshot_counts.size() ? b->snapshot_counts[k] : 0;
          g.p_snapshots.push_back({b->snapshot_id(k), n, m[qi(Q::p)], m[qi(Q::rho_s)] * m[qi(Q::T)]});
        }
      } else if (hi <= 0.0) {  // compaction
        xc.push_back(-dm);
        yc.push_back((*b)[Q::p].mean);
        sc.push_back((*b)[Q::p].se);
      } else {  // dilation, lo > 0
        xd.push_back(-dm);
        yd.push_back((*b)[Q::p].mean);
        sd.push_back((*b)[Q::p].se);
      }
    }
    g.compaction_bins = xc.size();
    g.dilation_bins = xd.size();
    g.mu_b_compaction = fit_line(xc, yc, sc);
    g.mu_b_dilation = fit_line(xd, yd, sd);
    g.J = fit_line(xj, yj, sj);
    out.push_back(g);
  }
  return out;
}

std::vector<ShearPoint> extract_shear(const BinTable& table) {
  if (table.axes.size() < 2 || table.axes[0].q != Q::phi || table.axes[1].q != Q::T) {
    throw std::invalid_argument("extract_shear: the axes must start with (phi, T)");
  }
  std::vector<ShearPoint> out;
  for (const Bin& b : table.bins) {
    ShearPoint s;
    s.i_phi = b.index[0];
    s.i_T = b.index[1];
    s.count = b.count;
    s.n_snapshots = b.n_snapshots;
    s.phi = b[Q::phi].mean;
    s.T = b[Q::T].mean;
    s.rho_s = b[Q::rho_s].mean;
    s.gamma_dot = b[Q::gamma_dot].mean;
    s.mu_s = derived(b, [](const auto& m) { return m[qi(Q::mu_s_num)] / m[qi(Q::mu_s_den)]; });
    s.mu_s_cell = from_stat(b, Q::mu_s);
    s.tau_s = from_stat(b, Q::tau_s);
    s.tau_s_kin = from_stat(b, Q::tau_s_kin);
    s.tau_s_gap = from_stat(b, Q::tau_s_gap);
    s.gas_work = from_stat(b, Q::gas_work);
    s.p = from_stat(b, Q::p);
    s.production = from_stat(b, Q::production);
    s.p_over_rho_T = derived(b, [](const auto& m) { return m[qi(Q::p)] / (m[qi(Q::rho_s)] * m[qi(Q::T)]); });
    out.push_back(s);
  }
  return out;
}

}  // namespace cgcm::analysis
