#include "figures/panels/mesh_pairs.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <iterator>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "figures/panels/helpers.hpp"

namespace cgcm::figures {

MeshSnapshots mesh_snapshots(const CsvTable& pressure, const CsvTable& per_snapshot,
                             const std::function<double(double)>& H, double phi_min, double mesh_d) {
  MeshSnapshots m;
  m.mesh_d = mesh_d;
  // (i_phi, i_T) -> H at the bin's mean phi, for the rows that enter (phi >= phi_min)
  std::map<std::pair<long, long>, double> h;
  for (std::size_t i = 0; i < pressure.rows.size(); ++i) {
    const double phi = at(pressure, i, "phi");
    if (!(phi >= phi_min)) continue;
    h[{std::lround(at(pressure, i, "i_phi")), std::lround(at(pressure, i, "i_T"))}] = H(phi);
  }
  // i_phi -> snapshot -> (sum n r, sum n)
  std::map<long, std::map<long, std::pair<double, double>>> acc;
  for (std::size_t i = 0; i < per_snapshot.rows.size(); ++i) {
    const long ip = std::lround(at(per_snapshot, i, "i_phi")), iT = std::lround(at(per_snapshot, i, "i_T"));
    const auto it = h.find({ip, iT});
    if (it == h.end()) continue;
    const double n = at(per_snapshot, i, "count");
    const double r = at(per_snapshot, i, "p") / at(per_snapshot, i, "rho_s_T") / it->second;
    if (!std::isfinite(r) || !(n > 0.0)) continue;
    const long s = std::lround(at(per_snapshot, i, "snapshot"));
    auto& [snr, sn] = acc[ip][s];
    snr += n * r;
    sn += n;
    const double t = at(per_snapshot, i, "time"), run = at(per_snapshot, i, "run");
    m.time.emplace(s, t);
    m.run.emplace(s, std::isfinite(run) ? std::lround(run) : -1L);
  }
  for (const auto& [ip, per] : acc) {
    for (const auto& [s, v] : per) m.r[ip][s] = {v.first / v.second, v.second};
  }
  return m;
}

namespace {
// mean and sample variance (n - 1) of v
std::pair<double, double> mean_var(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  const double mean = s / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return {mean, v.size() > 1 ? ss / static_cast<double>(v.size() - 1) : nan};
}

// The same snapshot index must be the same snapshot on both meshes (same runs, same t_min):
// empty, or why not.
std::string snapshot_mismatch(const MeshSnapshots& a, const MeshSnapshots& b) {
  for (const auto& [s, ta] : a.time) {
    const auto it = b.time.find(s);
    if (it == b.time.end()) continue;
    const double tb = it->second;
    const bool time_differs = std::isfinite(ta) && std::isfinite(tb) && std::abs(ta - tb) > 1e-9 * std::max(std::abs(ta), std::abs(tb));
    if (time_differs || a.run.at(s) != b.run.at(s)) {
      return fmt::format("snapshot {} is run {} at t = {:g} s on the {:g} d mesh but run {} at t = {:g} s on the "
                         "{:g} d mesh: not the same snapshots (analyse both meshes with the same runs and t_min)",
                         s, a.run.at(s), ta, a.mesh_d, b.run.at(s), tb, b.mesh_d);
    }
  }
  return {};
}

// One phi bin: its statistics and the paired snapshots s with d_is = r_ais - r_bis.
struct PairedBin {
  PhiPair p;
  std::vector<long> snaps;
  std::vector<double> d;
};

// dbar_i, se_i, W_i, the unpaired se and the between-mesh correlation of phi bin ip over the
// snapshots both meshes hold; false when fewer than 2.
bool pair_bin(long ip, const std::map<long, SnapshotR>& ra, const std::map<long, SnapshotR>& rb, PairedBin& bin) {
  bin.p.i_phi = ip;
  std::vector<double> xa, xb;
  double na = 0.0, nb = 0.0;
  for (const auto& [s, va] : ra) {
    const auto kt = rb.find(s);
    if (kt == rb.end()) continue;
    bin.snaps.push_back(s);
    bin.d.push_back(va.r - kt->second.r);
    xa.push_back(va.r);
    xb.push_back(kt->second.r);
    na += va.count;
    nb += kt->second.count;
  }
  if (bin.d.size() < 2) return false;
  const double n = static_cast<double>(bin.d.size());
  bin.p.n = bin.d.size();
  bin.p.weight = std::min(na, nb);
  const auto [md, vd] = mean_var(bin.d);
  bin.p.mean = md;
  bin.p.se = std::sqrt(vd / n);
  const auto [ma, va] = mean_var(xa);
  const auto [mb, vb] = mean_var(xb);
  bin.p.se_unpaired = std::sqrt((va + vb) / n);
  double cov = 0.0;
  for (std::size_t k = 0; k < xa.size(); ++k) cov += (xa[k] - ma) * (xb[k] - mb);
  cov /= n - 1.0;
  bin.p.corr = va > 0.0 && vb > 0.0 ? cov / std::sqrt(va * vb) : nan;
  return true;
}

// D, its se from the per-snapshot residuals e_s, the lag-1 autocorrelation and the unpaired
// se over the bins (see the header); W = sum W_i > 0.
void combine_bins(const std::vector<PairedBin>& bins, double W, const MeshSnapshots& a, PairedDifference& out) {
  std::map<long, double> e;
  double D = 0.0, var_unpaired = 0.0;
  for (const PairedBin& bin : bins) {
    const double w = bin.p.weight / W, n = static_cast<double>(bin.p.n);
    D += w * bin.p.mean;
    var_unpaired += w * w * bin.p.se_unpaired * bin.p.se_unpaired;
    for (std::size_t k = 0; k < bin.snaps.size(); ++k) e[bin.snaps[k]] += w * (bin.d[k] - bin.p.mean) / std::sqrt(n * (n - 1.0));
    out.bins.push_back(bin.p);
  }
  double var = 0.0, lag = 0.0;
  for (auto it = e.begin(); it != e.end(); ++it) {
    var += it->second * it->second;
    const auto next = std::next(it);
    // consecutive snapshots of one run (the realisation index follows time within a run)
    if (next != e.end() && next->first == it->first + 1 && a.run.at(it->first) == a.run.at(next->first)) {
      lag += it->second * next->second;
    }
  }
  out.value = D;
  out.n_snapshots = e.size();
  out.se_unpaired = std::sqrt(var_unpaired);
  out.lag1 = var > 0.0 ? lag / var : nan;
  // AR(1) variance factor where rho1 is beyond the ~1/sqrt(n) scatter of independent snapshots
  if (out.lag1 > 2.0 / std::sqrt(static_cast<double>(e.size())) && out.lag1 < 1.0) {
    out.se_factor = std::sqrt((1.0 + out.lag1) / (1.0 - out.lag1));
  }
  out.se = std::sqrt(var) * out.se_factor;
}
}  // namespace

PairedDifference paired_difference(const MeshSnapshots& a, const MeshSnapshots& b) {
  PairedDifference out;
  out.problem = snapshot_mismatch(a, b);
  if (!out.problem.empty()) return out;
  // Per phi bin: the paired snapshots.
  std::vector<PairedBin> bins;
  for (const auto& [ip, ra] : a.r) {
    const auto jt = b.r.find(ip);
    if (jt == b.r.end()) continue;
    PairedBin bin;
    if (pair_bin(ip, ra, jt->second, bin)) bins.push_back(std::move(bin));
  }
  if (bins.empty()) return out;
  double W = 0.0;
  for (const PairedBin& bin : bins) W += bin.p.weight;
  if (!(W > 0.0)) return out;
  combine_bins(bins, W, a, out);
  return out;
}

}  // namespace cgcm::figures
