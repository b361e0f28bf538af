// Figure 21 (appendix D): samples per snapshot of every (phi, T) bin, kept (count >= min_count)
// and dropped, non-cohesive Fr_p = 65, <phi> = 0.3. Source: bins_phi_T.csv and the table-2
// rows of dropped_bins.csv (their edges reconstructed from the kept bins' uniform phi axis and
// logarithmic T axis).
#include <fmt/format.h>

#include "figures/panels/figures.hpp"
#include "figures/panels/helpers.hpp"

namespace cgcm::figures {

FigureResult figure_21(const Context& ctx) {
  FigureResult res;
  const Selector s = non_cohesive(65.0, 0.3);
  const auto runs = ctx.select(s);
  const CsvTable* t = runs.empty() ? nullptr : ctx.table(*runs.front(), 3, "bins_phi_T.csv");
  const CsvTable* dr = runs.empty() ? nullptr : ctx.table(*runs.front(), 3, "dropped_bins.csv");
  if (!t || t->rows.empty()) {
    res.skipped.push_back(skipped_msg("fig21", s));
    return res;
  }
  const RunEntry& r = *runs.front();
  const double vt2 = r.c.v_t * r.c.v_t, nsnap = total_snapshots(*t);
  Panel p = make_panel("fig21", "Fig. 21: samples per snapshot for a given local T and phi",
                       {{"i_phi", "1"}, {"i_T", "1"}, {"phi", "1"}, {"T_over_vt2", "1"}, {"count_per_snapshot", "1"},
                        {"count", "1"}, {"kept", "1"}},
                       "phi", "T / v_t^2", false, true);
  p.data.meta = source_meta(r, 3, "bins_phi_T.csv", *t);
  p.data.meta.push_back(fmt::format("count per snapshot = count / {:g} snapshots; kept = 1: count >= min_count, 0: "
                                    "dropped (dropped_bins.csv){}",
                                    nsnap, dr ? "" : " (dropped_bins.csv absent)"));
  const double w = at(*t, 0, "phi_hi") - at(*t, 0, "phi_lo");
  const double phi0 = at(*t, 0, "phi_lo") - w * at(*t, 0, "i_phi");
  const double q = at(*t, 0, "T_hi") / at(*t, 0, "T_lo");
  const double T0 = at(*t, 0, "T_lo") / std::pow(q, at(*t, 0, "i_T"));
  double min_kept = HUGE_VAL, n_kept = 0, n_drop = 0;
  auto add = [&](double iphi, double iT, double count, double kept) {
    const double phi = phi0 + w * (iphi + 0.5), T = T0 * std::pow(q, iT + 0.5);
    p.data.rows.push_back({kept, iphi, iT, phi, T / vt2, count / nsnap, count, kept});
  };
  for (std::size_t i = 0; i < t->rows.size(); ++i) {
    add(at(*t, i, "i_phi"), at(*t, i, "i_T"), at(*t, i, "count"), 1);
    min_kept = std::min(min_kept, at(*t, i, "count"));
    n_kept += at(*t, i, "count");
  }
  if (dr) {
    for (std::size_t i = 0; i < dr->rows.size(); ++i) {
      if (std::lround(at(*dr, i, "table")) != 2) continue;
      add(at(*dr, i, "i_phi"), at(*dr, i, "i_T"), at(*dr, i, "count"), 0);
      n_drop += at(*dr, i, "count");
    }
  }
  p.series.push_back({false, "phi", "T_over_vt2", "count_per_snapshot", nan, "samples per snapshot (colour)", "palette", -1});
  Check c{"fig21", "used_bins_have_100_samples",
          "every (phi, T) bin the analyses use holds ~100 samples or more (appendix D)",
          "min count of the kept bins >= 100"};
  c.statistic = min_kept;
  c.threshold = 100;
  c.status = min_kept >= 100 ? Status::pass : Status::fail;
  c.detail = fmt::format("{} kept bins, min count {:g}; {:.1f} % of the binned samples in kept bins", t->rows.size(),
                         min_kept, 100.0 * n_kept / (n_kept + n_drop));
  Domain every_bin;  // appendix D is about every bin an analysis uses, at any phi
  every_bin.phi_min = 0.0, every_bin.phi_max = 1.0;
  every_bin.rows = "every kept (phi, T) bin of bins_phi_T.csv";
  res.checks.push_back(with_domain(c, every_bin));
  res.panels.push_back(std::move(p));
  return res;
}

}  // namespace cgcm::figures
