#pragma once
// Shared pieces of the figure definitions: table columns, grouping by phi bin, weighted
// means, log-log slopes, the regime crossovers of Table 2, and the check rules.
#include <map>
#include <string>
#include <vector>

#include "closures/parameters.hpp"
#include "figures/panels/figure.hpp"

namespace cgcm::figures {

// ---------------------------------------------------------------- tables
// Column `name` of t (throws naming the table when absent).
[[nodiscard]] std::vector<double> col(const CsvTable& t, const std::string& name);
// Meta lines naming the source: run, run_dir (relative to the index's folder), mesh, file,
// and the table's own "runs:", "snapshots:" and "mesh" lines.
[[nodiscard]] std::vector<std::string> source_meta(const RunEntry& r, double mesh_d, const std::string& file,
                                                   const CsvTable& t);
// Legend text of a run: "Fr_p = 65, <phi> = 0.1" (+ ", Bo* = 960", ", beetstra") and the run
// name in brackets, so that two runs of one case (box sizes, seeds) stay apart.
[[nodiscard]] std::string run_label(const RunEntry& r);
// The value of the meta line "snapshots: N in total" of a cgcm-analyze table (NaN if absent).
[[nodiscard]] double total_snapshots(const CsvTable& t);

// Rows of t grouped by the integer column `key` (e.g. i_phi), in key order.
[[nodiscard]] std::map<long, std::vector<std::size_t>> group_rows(const CsvTable& t, const std::string& key);
// The i_phi group of t whose mean phi is closest to target, within tol (-1 if none).
[[nodiscard]] long phi_group_near(const CsvTable& t, double target, double tol = 0.016);

// n points from lo to hi, uniform or logarithmic.
[[nodiscard]] std::vector<double> grid(double lo, double hi, int n, bool log);

// Appends the curve y(x) over xs as series `key` to a {series, x, y} curve table.
void add_curve(CsvTable& curves, double key, const std::vector<double>& xs, const std::function<double(double)>& y);
[[nodiscard]] CsvTable curve_table(const std::string& title, const CsvColumn& x, const CsvColumn& y);
// A dashed slope line y = y0 (x/x0)^s through (x0, y0) over [lo, hi].
void add_slope_line(CsvTable& curves, double key, double lo, double hi, double x0, double y0, double s);

// ---------------------------------------------------------------- statistics
struct Mean {
  double value = nan, se = nan;
  std::size_t n = 0;
  bool weighted = false;
};
// Inverse-variance weighted mean of v when every se is finite and > 0; otherwise the plain
// mean with se = s/sqrt(n) (NaN for n < 2). NaN values are left out.
[[nodiscard]] Mean weighted_mean(const std::vector<double>& v, const std::vector<double>& se);
// Count-weighted mean of v, weights w = the number of cell samples behind each value (the
// `count` column of cgcm-analyze's bin tables): the mean over the cells of all the bins, not
// over the bins' se. value = sum w v / sum w, se = sqrt(sum w^2 se^2) / sum w (the bins are
// independent estimates). Entries with a non-finite v or se, or a weight that is not finite
// and > 0, are left out (n counts the rest). Unlike 1/se^2 weights, a bin of near-constant
// value (tiny se) but few cells does not set the mean (issue 16 section 2).
[[nodiscard]] Mean count_weighted_mean(const std::vector<double>& v, const std::vector<double>& se,
                                       const std::vector<double>& w);

struct SlopeFit {
  double slope = nan, se = nan, intercept = nan;
  std::size_t n = 0;
  double decades = 0.0;  // span of log10 x
  bool ok = false;
};
// Weighted fit of ln y against ln x (sigma_ln y = se/y), points with y > 0 and finite se.
[[nodiscard]] SlopeFit log_slope(const std::vector<double>& x, const std::vector<double>& y,
                                 const std::vector<double>& se);
// Weighted fit of y against x.
[[nodiscard]] SlopeFit lin_slope(const std::vector<double>& x, const std::vector<double>& y,
                                 const std::vector<double>& se);

// Ratio a/b with the first-order se (independent errors).
[[nodiscard]] double ratio_se(double a, double sa, double b, double sb);

// ---------------------------------------------------------------- Table 2 regimes
// T where mu_s,g = mu_s,c (eq. 3.13): low-T regime below, high-T above.
[[nodiscard]] double crossover_T_mu(double phi, const closures::Parameters& p);
// T where J_coll,g = J_0 (eq. 3.23 at div u_s = 0). Not T_mu (errata #24).
[[nodiscard]] double crossover_T_J(double phi, const closures::Parameters& p);
// Factor kept between a bin and the model crossover before it counts as in a regime: the
// data cross over smoothly while min() is sharp.
inline constexpr double regime_margin = 2.0;

// ---------------------------------------------------------------- domains
// Where a check tests the paper's claim (issue 16 section 2). The paper studies
// 0.1 < phi < 0.6 (appendix C: ~10 particles per 3 d cell at phi = 0.2, so statistics are
// particle-number independent, Capecelatro et al. 2015; below phi = 0.1 a 3 d cell holds
// 1-5 particles) and the closures are capped at phi_c = 0.61 (g0 of eq. 3.6), so a bin at
// phi > 0.6 tests the cap, not the model. The rules below take a Domain: groups whose phi
// lies outside are left out (GroupResult::Outcome::outside_domain), and the check is
// Status::not_applicable when nothing is left or when no run of the check is in it (a
// cohesive run that is a static clump, fluidization()). The figure's own row filter
// (regime: T > 2 T_J, T < T_c/10, ...) is stated in `rows` so that checks.csv carries it.
struct Domain {
  double phi_min = 0.1, phi_max = 0.6;
  std::string rows;             // the figure's row filter, applied by the figure; "" = all (phi, T) bins
  bool fluidized_runs = false;  // cohesive checks: only runs that are not a static clump
  std::size_t n_runs = 0, n_static = 0;  // runs offered to admit() / found static
  std::string excluded;         // the static runs left out, with their numbers
  // Runs that are slugs (slug_layer_phi_min), whose groups lie outside the domain: the
  // paper's suspensions have no plug spanning the cross-section. Filled by exclude_slugs or
  // by admit (cohesive checks); labels of per-run groups begin with the run's name.
  bool suspension_runs = false;  // set by exclude_slugs and for cohesive checks
  std::vector<std::string> slug_runs;
  std::string slug_text;
  [[nodiscard]] bool contains_phi(double phi) const { return !(phi < phi_min) && !(phi > phi_max); }  // NaN: in
  // Whether run `name` is one of slug_runs, and whether a per-run group ("<run> phi 0.434
  // ...") belongs to one.
  [[nodiscard]] bool slug_run(const std::string& name) const;
  [[nodiscard]] bool slug_group(const std::string& label) const;
  // Records every run of `runs` that is a slug.
  void exclude_slugs(const Context& ctx, const std::vector<const RunEntry*>& runs);
  // With fluidized_runs: whether run r counts (neither a static clump nor a slug); one that
  // does not is recorded.
  bool admit(const Context& ctx, const RunEntry& r);
  // Non-empty when the check's data lie outside the domain as a whole (every run static).
  [[nodiscard]] std::string outside() const;
  [[nodiscard]] std::string text() const;  // human-readable, appended to the tolerance
  [[nodiscard]] std::string spec() const;  // machine-readable: "phi=0.1:0.6;rows=...;runs=fluidized"
};
// A cohesive check's domain: the paper's phi range, fluidized runs only, rows as stated.
[[nodiscard]] Domain cohesive_domain(std::string rows = "");

// A run is a static clump, not a fluidized suspension, when its agitation cannot move a
// particle by a tenth of its diameter within the Stokes relaxation time over which drag
// damps it: lambda = sqrt(<T>) tau_st / d < 0.1, <T> the mean granular temperature of the
// analysed snapshots (snapshot_series.csv T_mean; else the count-weighted T of the
// bins_phi_T bins). Such a run sits in the paper's "static state" (section 3.2.3: the shear
// stress does not overcome tau_y), not in the regimes of figs. 12-17. Quick profile: the
// Bo* = 960 slug has lambda ~ 0.01 (Z ~ 4.3, enduring contacts), the fluidized runs
// lambda ~ 2-6 (non-cohesive <phi> = 0.3: 2.4, Bo* = 96: ~2).
inline constexpr double fluidized_lambda_min = 0.1;
// A run is a slug when, over its analysed snapshots (median), the densest horizontal layer
// of mapping cells has a mean phi of at least 0.55: a packed plug spans the cross-section
// (snapshot_series.csv phi_layer_max). Measured: every slug 0.56-0.62 (quick <phi> = 0.3
// runs 0.61-0.62, workstation Fr65_phi0.3 0.60, Fr799_phi0.3 0.62, the cohesive Bo960
// 0.56-0.59), every suspension at most 0.49 (Fr65_phi0.3's fluidized window 0.42-0.49,
// Fr19_phi0.3 0.43, dilute runs <= 0.25).
inline constexpr double slug_layer_phi_min = 0.55;
struct Fluidization {
  bool known = false;      // a table to judge from was found (unknown: counted as fluidized)
  bool fluidized = true;
  bool layer_known = false, slug = false;  // from phi_layer_max (absent in older tables: not a slug)
  double T_mean = nan, Z_mean = nan, lambda = nan, layer_phi = nan;
  std::string text;  // "Fr65_phi0.3_Bo960: sqrt(<T>) tau_st / d = 0.011 (< 0.1), <T> = ..., Z = 4.3 (snapshot_series.csv)"
};
[[nodiscard]] Fluidization fluidization(const Context& ctx, const RunEntry& r, double mesh_d = 3.0);

// ---------------------------------------------------------------- checks
// Every rule takes the check's Domain (default: the paper's phi range), appends its text to
// the tolerance, stores its spec in Check::domain, and returns not applicable when the data
// lie outside it.
// Slope of log y vs log x equals `expected`: pass when |s - expected| <= 3 se + allowance.
// Not enough data when fewer than 3 points, less than 0.6 decades of x, or se > allowance
// (the fit could not tell the expected slope from one `allowance` away).
[[nodiscard]] Check slope_check(const std::string& fig, const std::string& name, const std::string& claim,
                                const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<double>& se, double expected, double allowance,
                                const std::string& why, const Domain& dom = {});

// Collapse onto a model: groups (e.g. a run's phi bin) of ratios data/model with se; each
// group's mean must lie within tol + 2 se of 1. The group's mean is count-weighted
// (count_weighted_mean: each T bin by its number of cell samples, `count`), i.e. the mean
// over the group's cells; a group without counts (count not one finite value > 0 per finite
// r) falls back to the 1/se^2-weighted mean, and the tolerance text says how many groups did.
// Groups whose se exceeds tol are uninformative and left out (their pass would mean
// nothing), unless they lie beyond tol + 3 se of 1: a significant deviation fails whatever
// its se. Fewer than min_groups informative groups and none failing: not enough data. Groups whose phi (the mean phi of its bins; NaN: not
// a phi group) is outside the domain are left out; if every group is outside: not applicable.
struct RatioGroup {
  std::string label;
  std::vector<double> r, se;
  double phi = nan;
  std::vector<double> count;  // cell samples behind each r (the bin table's `count`); empty: none
};
// Whether g carries a usable count for every finite ratio (collapse_check weights by count).
[[nodiscard]] bool has_counts(const RatioGroup& g);
// The `count` column of t at row i (NaN when t has none: the group then has no counts).
[[nodiscard]] double count_at(const CsvTable& t, std::size_t i);
// Cell samples behind the fits of bulk_viscosity.csv and pte_balance.csv, per (i_phi, i_T):
// the summed `count` of bins_phi_T_div.csv's div bins on the compaction side (div_hi <= 0),
// the dilation side (div_lo > 0) and of all of them (the J fit uses every div bin), as
// cgcm-analyze's extract_div_groups splits them.
struct DivCounts {
  double compaction = 0.0, dilation = 0.0, all = 0.0;
};
[[nodiscard]] std::map<std::pair<long, long>, DivCounts> div_counts(const CsvTable& div_table);
[[nodiscard]] Check collapse_check(const std::string& fig, const std::string& name, const std::string& claim,
                                   const std::vector<RatioGroup>& groups, double tol, const std::string& why,
                                   std::size_t min_groups = 3, const Domain& dom = {});

// A signed quantity is significantly of the given sign: sign * value > k se (k = 3).
// The values must be those inside dom (the figure filters them with dom.contains_phi).
[[nodiscard]] Check sign_check(const std::string& fig, const std::string& name, const std::string& claim,
                               const Mean& m, int sign, const std::string& why, const Domain& dom = {},
                               double k = 3.0);

// A check that cannot be done: the reason says what data is missing.
[[nodiscard]] Check not_enough(const std::string& fig, const std::string& name, const std::string& claim,
                               const std::string& tolerance, const std::string& reason, const Domain& dom = {});
// A check whose data lie outside its domain: the reason says where, with numbers.
[[nodiscard]] Check not_applicable(const std::string& fig, const std::string& name, const std::string& claim,
                                   const std::string& tolerance, const std::string& reason, const Domain& dom = {});
// A check built by hand: its domain stated (text appended to the tolerance, spec stored), and
// not applicable (keeping the claim) when dom.outside() is non-empty.
[[nodiscard]] Check with_domain(Check c, const Domain& dom);

[[nodiscard]] std::string fmt_g(double v);

}  // namespace cgcm::figures

namespace cgcm::figures {

// Value of column `name` in row i of t.
[[nodiscard]] inline double at(const CsvTable& t, std::size_t i, const std::string& name) {
  return t.rows[i][t.column(name)];
}
// "figNN<p>: skipped: needs runs with <selector>"
[[nodiscard]] std::string skipped_msg(const std::string& id, const Selector& s, const std::string& extra = "");
// A panel with a data table whose columns are series + cols.
[[nodiscard]] Panel make_panel(const std::string& id, const std::string& title, const std::vector<CsvColumn>& cols,
                               const std::string& xlabel, const std::string& ylabel, bool logx, bool logy);
// Non-cohesive Wen & Yu runs of the paper's Froude numbers (figs. 3b, 5b, 7, 9: "various Fr_p
// and <phi>"), mesh 3 d.
[[nodiscard]] Selector non_cohesive(std::optional<double> Fr = std::nullopt, std::optional<double> phi = std::nullopt);

}  // namespace cgcm::figures

namespace cgcm::figures {

// A scaled quantity vs phi for a set of runs, one series per run, one model line, and the
// collapse check of the data onto the model (Figs. 7, 9, 10).
struct VsPhiSpec {
  std::string id, title, ylabel, yname, file;
  // raw value and se of row i (NaN: leave the row out)
  std::function<std::pair<double, double>(const CsvTable&, std::size_t)> value;
  // the paper's scale of the value at (phi, T) for run r (value / scale is plotted)
  std::function<double(double phi, double T, const RunEntry& r)> scale;
  // the scaled model line
  std::function<double(double phi, const closures::Parameters&)> model;
  // which rows belong to the panel (e.g. the high-T regime)
  std::function<bool(double phi, double T, const closures::Parameters&)> keep;
  std::string model_label, model_style = "dashed", check_name, claim, why, keep_text;
  double tol = 0.2;
  // The collapse weights (cell samples per bin): the table's `count` column, or, for a table
  // of per-(phi, T) fits without one (pte_balance.csv), the summed count of the (phi, T)
  // bin's div bins in bins_phi_T_div.csv (DivCounts::all).
  bool count_from_div_bins = false;
};
void vs_phi_panel(const Context& ctx, const Selector& sel, const VsPhiSpec& spec, FigureResult& res);

}  // namespace cgcm::figures

namespace cgcm::figures {
// T below which the cohesive correction of eq. (3.28) dominates the kinetic pressure:
// |p_coh - rho_s H T| / (rho_s H) (Table 2; 0 where the correction vanishes).
[[nodiscard]] double cohesive_T(double phi, const closures::Parameters& p);
// The run's fields.pvd folder written by cgcm-analyze (DIR/fields/run*/), empty if none.
[[nodiscard]] fs::path fields_dir(const RunEntry& r, double mesh_d = 3.0);
// Cohesive selector: Fr_p = 65, <phi> = 0.3, Bo* = bo (0: non-cohesive), Wen & Yu.
[[nodiscard]] Selector cohesive(double bo);
}  // namespace cgcm::figures

namespace cgcm::figures {
// Rows of t whose integer column `key` equals value (by value: safe in a range-for).
[[nodiscard]] std::vector<std::size_t> rows_where(const CsvTable& t, const std::string& key, long value);
}  // namespace cgcm::figures
