#include "figures/panels/helpers.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "closures/non_cohesive.hpp"
#include "figures/analysis/least_squares.hpp"

namespace cgcm::figures {

std::string fmt_g(double v) { return fmt::format("{:.4g}", v); }

std::vector<double> col(const CsvTable& t, const std::string& name) { return t.values(name); }

std::vector<std::string> source_meta(const RunEntry& r, double mesh_d, const std::string& file, const CsvTable& t) {
  std::vector<std::string> m;
  m.push_back(fmt::format("source: run {} ({}), {}, mesh {:g} d, table {}", r.name, r.run_dir_shown.string(),
                          run_label(r), mesh_d, file));
  for (const auto& line : t.meta) {
    if (line.starts_with("snapshots:") || line.starts_with("mesh") || line.starts_with("runs:")) {
      m.push_back("  " + r.name + " " + line);
    }
  }
  return m;
}

std::string run_label(const RunEntry& r) {
  std::string s = fmt::format("Fr_p = {:.0f}, <phi> = {:g}", r.c.Fr_p, r.c.phi_mean);
  if (r.c.Bo >= 1.0) s += fmt::format(", Bo* = {:.0f}", r.c.Bo);
  if (r.c.drag != "wen_yu") s += ", " + r.c.drag;
  return s + " (" + r.name + ")";  // the run's name: two runs of one case (box sizes, seeds) stay apart
}

double total_snapshots(const CsvTable& t) {
  for (const auto& line : t.meta) {
    if (line.starts_with("snapshots: ")) return std::atof(line.c_str() + 11);
  }
  return nan;
}

std::map<long, std::vector<std::size_t>> group_rows(const CsvTable& t, const std::string& key) {
  std::map<long, std::vector<std::size_t>> g;
  const std::size_t c = t.column(key);
  for (std::size_t i = 0; i < t.rows.size(); ++i) g[std::lround(t.rows[i][c])].push_back(i);
  return g;
}

long phi_group_near(const CsvTable& t, double target, double tol) {
  const std::size_t cphi = t.column("phi");
  long best = -1;
  double best_d = tol;
  for (const auto& [k, rows] : group_rows(t, "i_phi")) {
    double s = 0.0;
    std::size_t n = 0;
    for (std::size_t i : rows) {
      if (std::isfinite(t.rows[i][cphi])) {
        s += t.rows[i][cphi];
        ++n;
      }
    }
    if (n == 0) continue;
    const double dphi = std::abs(s / static_cast<double>(n) - target);
    if (dphi <= best_d) {
      best_d = dphi;
      best = k;
    }
  }
  return best;
}

std::vector<double> grid(double lo, double hi, int n, bool log) {
  std::vector<double> x;
  for (int i = 0; i < n; ++i) {
    const double t = n > 1 ? static_cast<double>(i) / (n - 1) : 0.0;
    x.push_back(log ? lo * std::pow(hi / lo, t) : lo + (hi - lo) * t);
  }
  return x;
}

CsvTable curve_table(const std::string& title, const CsvColumn& x, const CsvColumn& y) {
  CsvTable c;
  c.title = title;
  c.columns = {{"series", "1"}, x, y};
  return c;
}

void add_curve(CsvTable& curves, double key, const std::vector<double>& xs, const std::function<double(double)>& y) {
  for (double x : xs) curves.rows.push_back({key, x, y(x)});
}

void add_slope_line(CsvTable& curves, double key, double lo, double hi, double x0, double y0, double s) {
  add_curve(curves, key, grid(lo, hi, 2, true), [&](double x) { return y0 * std::pow(x / x0, s); });
}

Mean weighted_mean(const std::vector<double>& v, const std::vector<double>& se) {
  Mean m;
  bool all_se = true;
  std::vector<double> vv, ss;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) continue;
    vv.push_back(v[i]);
    const double s = i < se.size() ? se[i] : nan;
    ss.push_back(s);
    if (!(std::isfinite(s) && s > 0.0)) all_se = false;
  }
  m.n = vv.size();
  if (m.n == 0) return m;
  if (all_se) {
    double sw = 0.0, swx = 0.0;
    for (std::size_t i = 0; i < vv.size(); ++i) {
      const double w = 1.0 / (ss[i] * ss[i]);
      sw += w;
      swx += w * vv[i];
    }
    m.value = swx / sw;
    m.se = 1.0 / std::sqrt(sw);
    m.weighted = true;
    return m;
  }
  double s = 0.0;
  for (double x : vv) s += x;
  m.value = s / static_cast<double>(m.n);
  if (m.n >= 2) {
    double ss2 = 0.0;
    for (double x : vv) ss2 += (x - m.value) * (x - m.value);
    m.se = std::sqrt(ss2 / static_cast<double>(m.n - 1) / static_cast<double>(m.n));
  }
  return m;
}

Mean count_weighted_mean(const std::vector<double>& v, const std::vector<double>& se, const std::vector<double>& w) {
  Mean m;
  double sw = 0.0, swx = 0.0, sw2s2 = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double s = i < se.size() ? se[i] : nan, wi = i < w.size() ? w[i] : nan;
    if (!std::isfinite(v[i]) || !std::isfinite(s) || !(std::isfinite(wi) && wi > 0.0)) continue;
    sw += wi;
    swx += wi * v[i];
    sw2s2 += wi * wi * s * s;
    ++m.n;
  }
  if (m.n == 0) return m;
  m.value = swx / sw;
  m.se = std::sqrt(sw2s2) / sw;
  m.weighted = true;
  return m;
}

namespace {
SlopeFit fit(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& se, bool log) {
  std::vector<double> fx, fy, fs;
  double xmin = HUGE_VAL, xmax = -HUGE_VAL;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
    if (log && (x[i] <= 0.0 || y[i] <= 0.0)) continue;
    const double s = i < se.size() ? se[i] : nan;
    fx.push_back(log ? std::log(x[i]) : x[i]);
    fy.push_back(log ? std::log(y[i]) : y[i]);
    fs.push_back(log ? s / y[i] : s);
    xmin = std::min(xmin, x[i]);
    xmax = std::max(xmax, x[i]);
  }
  SlopeFit f;
  f.n = fx.size();
  if (f.n >= 1 && log) f.decades = std::log10(xmax / xmin);
  if (f.n < 2) return f;
  const analysis::LinearFit lf = analysis::fit_line(fx, fy, fs);
  f.ok = lf.ok;
  f.slope = lf.slope;
  f.se = lf.se_slope;
  f.intercept = lf.intercept;
  return f;
}
}  // namespace

SlopeFit log_slope(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& se) {
  return fit(x, y, se, true);
}
SlopeFit lin_slope(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& se) {
  return fit(x, y, se, false);
}

double ratio_se(double a, double sa, double b, double sb) {
  const double r = a / b;
  return std::abs(r) * std::sqrt((sa / a) * (sa / a) + (sb / b) * (sb / b));
}

double crossover_T_mu(double phi, const closures::Parameters& p) {
  const double c = closures::shear_viscosity_collisional(phi, 1.0, p);
  const double g = closures::shear_viscosity_gravitational(phi, 1.0, p);
  return (c / g) * (c / g);
}

double crossover_T_J(double phi, const closures::Parameters& p) {
  const double e = closures::effective_restitution(p);
  const double c = closures::dissipation_J0(phi, 1.0, e, p);
  const double g = closures::dissipation_gravitational(phi, 1.0, e, p);
  return (c / g) * (c / g);
}

const char* status_name(Status s) {
  switch (s) {
    case Status::pass: return "pass";
    case Status::fail: return "fail";
    case Status::not_enough_data: return "not enough data";
    case Status::not_applicable: return "not applicable";
  }
  return "?";
}

const char* outcome_name(GroupResult::Outcome o) {
  switch (o) {
    case GroupResult::Outcome::pass: return "pass";
    case GroupResult::Outcome::fail: return "fail";
    case GroupResult::Outcome::uninformative: return "uninformative";
    case GroupResult::Outcome::outside_domain: return "outside the domain";
  }
  return "?";
}

// ---------------------------------------------------------------- domains
std::string Domain::text() const {
  std::string s = fmt::format("domain: {:g} <= phi <= {:g} (the paper's range, appendix C)", phi_min, phi_max);
  if (!rows.empty()) s += "; rows: " + rows;
  if (fluidized_runs)
    s += fmt::format("; fluidized runs only (sqrt(<T>) tau_st / d >= {:g}; a static clump is not applicable)",
                     fluidized_lambda_min);
  if (suspension_runs)
    s += fmt::format("; suspensions only (a slug, whose densest horizontal layer has phi >= {:g}, is not applicable)",
                     slug_layer_phi_min);
  return s;
}

std::string Domain::spec() const {
  std::string s = fmt::format("phi={:g}:{:g}", phi_min, phi_max);
  if (!rows.empty()) s += ";rows=" + rows;
  if (fluidized_runs) s += fmt::format(";runs=fluidized(sqrt(T)tau_st/d>={:g})", fluidized_lambda_min);
  if (suspension_runs) s += fmt::format(";runs=suspension(layer_phi<{:g})", slug_layer_phi_min);
  return s;
}

bool Domain::admit(const Context& ctx, const RunEntry& r) {
  ++n_runs;
  if (!fluidized_runs) return true;
  const Fluidization f = fluidization(ctx, r);
  if (f.fluidized && !f.slug) return true;
  ++n_static;
  if (f.slug && f.fluidized) slug_runs.push_back(r.name);
  excluded += (excluded.empty() ? "" : "; ") + f.text;
  return false;
}

bool Domain::slug_run(const std::string& name) const {
  return std::find(slug_runs.begin(), slug_runs.end(), name) != slug_runs.end();
}

bool Domain::slug_group(const std::string& label) const {
  const std::size_t space = label.find(' ');
  return space != std::string::npos && slug_run(label.substr(0, space));
}

void Domain::exclude_slugs(const Context& ctx, const std::vector<const RunEntry*>& runs) {
  suspension_runs = true;
  for (const RunEntry* r : runs) {
    const Fluidization f = fluidization(ctx, *r);
    if (!f.slug) continue;
    slug_runs.push_back(r->name);
    slug_text += (slug_text.empty() ? "" : "; ") + f.text;
  }
}

std::string Domain::outside() const {
  if (fluidized_runs && n_runs > 0 && n_static == n_runs)
    return fmt::format("every run of the check is a static clump or a slug, not a fluidized suspension: {}", excluded);
  return "";
}

Domain cohesive_domain(std::string rows) {
  Domain d;
  d.rows = std::move(rows);
  d.fluidized_runs = true;
  d.suspension_runs = true;
  return d;
}

Fluidization fluidization(const Context& ctx, const RunEntry& r, double mesh_d) {
  Fluidization f;
  std::string source;
  if (const CsvTable* t = ctx.table(r, mesh_d, "snapshot_series.csv"); t && t->has_column("T_mean")) {
    double sT = 0.0, sZ = 0.0;
    std::size_t n = 0, nz = 0;
    const bool has_a = t->has_column("analysed"), has_z = t->has_column("Z_mean");
    const bool has_layer = t->has_column("phi_layer_max");
    std::vector<double> layers;
    for (std::size_t i = 0; i < t->rows.size(); ++i) {
      if (has_a && !(at(*t, i, "analysed") > 0.5)) continue;  // warm-up snapshots
      if (has_layer && std::isfinite(at(*t, i, "phi_layer_max"))) layers.push_back(at(*t, i, "phi_layer_max"));
      const double T = at(*t, i, "T_mean");
      if (!std::isfinite(T)) continue;
      sT += T, ++n;
      if (has_z && std::isfinite(at(*t, i, "Z_mean"))) sZ += at(*t, i, "Z_mean"), ++nz;
    }
    if (!layers.empty()) {
      std::sort(layers.begin(), layers.end());
      const std::size_t m = layers.size();
      f.layer_phi = m % 2 ? layers[m / 2] : 0.5 * (layers[m / 2 - 1] + layers[m / 2]);
      f.layer_known = true;
      f.slug = f.layer_phi >= slug_layer_phi_min;
    }
    if (n > 0) {
      f.T_mean = sT / static_cast<double>(n);
      f.Z_mean = nz ? sZ / static_cast<double>(nz) : nan;
      source = fmt::format("snapshot_series.csv, {} analysed snapshots", n);
    }
  }
  if (!std::isfinite(f.T_mean)) {
    if (const CsvTable* t = ctx.table(r, mesh_d, "bins_phi_T.csv"); t && t->has_column("count")) {
      double sw = 0.0, sT = 0.0, sZ = 0.0;
      const bool has_z = t->has_column("Z");
      for (std::size_t i = 0; i < t->rows.size(); ++i) {
        const double w = at(*t, i, "count"), T = at(*t, i, "T");
        if (!(w > 0) || !std::isfinite(T)) continue;
        sw += w, sT += w * T;
        if (has_z) sZ += w * at(*t, i, "Z");
      }
      if (sw > 0) {
        f.T_mean = sT / sw;
        f.Z_mean = has_z ? sZ / sw : nan;
        source = "bins_phi_T.csv, count-weighted";
      }
    }
  }
  if (!std::isfinite(f.T_mean) || !(r.c.tau_st > 0) || !(r.c.d > 0)) {
    f.text = r.name + ": no snapshot_series.csv or bins_phi_T.csv to judge fluidization from (counted as fluidized)";
    return f;
  }
  f.known = true;
  f.lambda = std::sqrt(std::max(f.T_mean, 0.0)) * r.c.tau_st / r.c.d;
  f.fluidized = f.lambda >= fluidized_lambda_min;
  f.text = fmt::format("{}: sqrt(<T>) tau_st / d = {:.3g} ({} {:g}), <T> = {:.3g} m^2/s^2 = {:.3g} v_t^2, Z = {:.3g} ({})",
                       r.name, f.lambda, f.fluidized ? ">=" : "<", fluidized_lambda_min, f.T_mean,
                       f.T_mean / (r.c.v_t * r.c.v_t), f.Z_mean, source);
  if (f.layer_known)
    f.text += fmt::format("; densest horizontal layer phi {:.3g} (median), {} {:g}: {}", f.layer_phi,
                          f.slug ? ">=" : "<", slug_layer_phi_min, f.slug ? "a slug" : "no plug spans the box");
  return f;
}

namespace {
std::string with_domain_text(const std::string& tolerance, const Domain& dom) {
  return tolerance.empty() ? dom.text() : tolerance + "; " + dom.text();
}
}  // namespace

Check not_enough(const std::string& fig, const std::string& name, const std::string& claim,
                 const std::string& tolerance, const std::string& reason, const Domain& dom) {
  Check c{fig, name, claim, with_domain_text(tolerance, dom)};
  c.domain = dom.spec();
  if (const std::string o = dom.outside(); !o.empty()) {
    c.status = Status::not_applicable;
    c.detail = o;
    return c;
  }
  c.status = Status::not_enough_data;
  c.detail = reason + std::string(kNeedsMoreData);
  return c;
}

Check not_applicable(const std::string& fig, const std::string& name, const std::string& claim,
                     const std::string& tolerance, const std::string& reason, const Domain& dom) {
  Check c{fig, name, claim, with_domain_text(tolerance, dom)};
  c.domain = dom.spec();
  c.status = Status::not_applicable;
  c.detail = reason;
  return c;
}

Check with_domain(Check c, const Domain& dom) {
  c.tolerance = with_domain_text(c.tolerance, dom);
  c.domain = dom.spec();
  if (const std::string o = dom.outside(); !o.empty()) {
    c.status = Status::not_applicable;
    c.statistic = c.threshold = nan;
    c.detail = o;
  }
  return c;
}

Check slope_check(const std::string& fig, const std::string& name, const std::string& claim,
                  const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& se,
                  double expected, double allowance, const std::string& why, const Domain& dom) {
  const std::string tol =
      fmt::format("|slope - {:g}| <= 3 se + {:g} (weighted log-log fit, se of the bins; {:g}: {})", expected, allowance,
                  allowance, why);
  if (const std::string o = dom.outside(); !o.empty()) return not_applicable(fig, name, claim, tol, o, dom);
  const SlopeFit f = log_slope(x, y, se);
  if (f.n < 3 || f.decades < 0.6) {
    return not_enough(fig, name, claim, tol,
                      fmt::format("{} bins over {:.2f} decades (needs >= 3 over >= 0.6)", f.n, f.decades), dom);
  }
  if (!f.ok || !std::isfinite(f.se) || f.se > allowance) {
    return not_enough(fig, name, claim, tol,
                      fmt::format("slope {:.3f} +- {:.3f}: se above the allowance {:g}", f.slope, f.se, allowance), dom);
  }
  Check c{fig, name, claim, with_domain_text(tol, dom)};
  c.domain = dom.spec();
  c.statistic = f.slope;
  c.threshold = 3.0 * f.se + allowance;
  c.status = std::abs(f.slope - expected) <= c.threshold ? Status::pass : Status::fail;
  c.detail = fmt::format("slope {:.4f} +- {:.4f} from {} bins over {:.2f} decades", f.slope, f.se, f.n, f.decades);
  return c;
}

bool has_counts(const RatioGroup& g) {
  if (g.count.size() != g.r.size()) return false;
  for (std::size_t i = 0; i < g.r.size(); ++i) {
    if (std::isfinite(g.r[i]) && !(std::isfinite(g.count[i]) && g.count[i] > 0.0)) return false;
  }
  return true;
}

double count_at(const CsvTable& t, std::size_t i) { return t.has_column("count") ? at(t, i, "count") : nan; }

std::map<std::pair<long, long>, DivCounts> div_counts(const CsvTable& t) {
  std::map<std::pair<long, long>, DivCounts> out;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    DivCounts& c = out[{std::lround(at(t, i, "i_phi")), std::lround(at(t, i, "i_T"))}];
    const double n = at(t, i, "count");
    c.all += n;
    if (at(t, i, "div_u_s_hi") <= 0.0) c.compaction += n;
    if (at(t, i, "div_u_s_lo") > 0.0) c.dilation += n;
  }
  return out;
}

Check collapse_check(const std::string& fig, const std::string& name, const std::string& claim,
                     const std::vector<RatioGroup>& groups, double tol, const std::string& why, std::size_t min_groups,
                     const Domain& dom) {
  std::size_t n_uncounted = 0;
  for (const RatioGroup& g : groups) n_uncounted += has_counts(g) ? 0 : 1;
  const std::string mean_text =
      n_uncounted == 0 ? std::string("count-weighted mean over T bins")
      : n_uncounted == groups.size()
          ? std::string("1/se^2-weighted mean over T bins: the tables give no cell counts")
          : fmt::format("count-weighted mean over T bins; 1/se^2-weighted for the {} of {} groups without cell counts",
                        n_uncounted, groups.size());
  const std::string rule = fmt::format(
      "every group (run, phi bin; {}) within {:g} + 2 se of 1; groups with se > {:g} left out unless beyond {:g} + 3 se "
      "of 1; >= {} groups to pass ({})",
      mean_text, tol, tol, tol, min_groups, why);
  if (const std::string o = dom.outside(); !o.empty()) return not_applicable(fig, name, claim, rule, o, dom);
  std::size_t used = 0, n_outside = 0, n_slug = 0;
  double worst = -HUGE_VAL;
  std::string worst_label, failing, outside;
  std::size_t n_fail = 0;
  std::vector<GroupResult> results;
  for (const RatioGroup& g : groups) {
    const Mean m = has_counts(g) ? count_weighted_mean(g.r, g.se, g.count) : weighted_mean(g.r, g.se);
    GroupResult gr{g.label, m.value, m.se, GroupResult::Outcome::uninformative};
    if (!dom.contains_phi(g.phi)) {
      gr.outcome = GroupResult::Outcome::outside_domain;
      ++n_outside;
      if (outside.size() < 200) outside += fmt::format("{} {}", outside.empty() ? "" : ";", g.label);
      results.push_back(gr);
      continue;
    }
    if (dom.slug_group(g.label)) {
      gr.outcome = GroupResult::Outcome::outside_domain;
      ++n_slug;
      results.push_back(gr);
      continue;
    }
    // A group with se > tol cannot show that it collapses (a pass would mean nothing), but
    // one beyond tol + 3 se of 1 deviates significantly whatever its se: it is tested. 3 se
    // as the slope and sign rules: such wide groups are many, so 2 se would fail checks on noise.
    const double excess = std::abs(m.value - 1.0) - 2.0 * m.se;
    const bool significant = std::abs(m.value - 1.0) - 3.0 * m.se > tol;
    if (m.n == 0 || !std::isfinite(m.se) || (m.se > tol && !significant)) {
      results.push_back(gr);
      continue;
    }
    ++used;
    if (excess > worst) {
      worst = excess;
      worst_label = fmt::format("{}: {:.3f} +- {:.3f}", g.label, m.value, m.se);
    }
    gr.outcome = excess > tol ? GroupResult::Outcome::fail : GroupResult::Outcome::pass;
    if (excess > tol) {
      ++n_fail;
      if (failing.size() < 300)
        failing += fmt::format("{} {} ({:.3f} +- {:.3f})", failing.empty() ? "" : ";", g.label, m.value, m.se);
    }
    results.push_back(gr);
  }
  std::string out_note =
      n_outside ? fmt::format("; {} groups outside {:g} <= phi <= {:g} left out:{}", n_outside, dom.phi_min, dom.phi_max,
                              outside)
                : "";
  if (n_slug) out_note += fmt::format("; {} groups of slug runs left out ({})", n_slug, dom.slug_text);
  if (n_slug > 0 && n_outside + n_slug == groups.size()) {
    Check c = not_applicable(fig, name, claim, rule, fmt::format("every group lies outside the domain{}", out_note), dom);
    c.groups = std::move(results);
    return c;
  }
  if (n_outside > 0 && n_outside == groups.size()) {
    Check c = not_applicable(fig, name, claim, rule,
                             fmt::format("all {} groups lie outside {:g} <= phi <= {:g}:{}", n_outside, dom.phi_min,
                                         dom.phi_max, outside),
                             dom);
    c.groups = std::move(results);
    return c;
  }
  if (used < min_groups && n_fail == 0) {  // too few groups to pass; a significant failure fails anyway
    Check c = not_enough(fig, name, claim, rule,
                         fmt::format("{} informative groups of {} (needs {}){}", used, groups.size() - n_outside - n_slug,
                                     min_groups, out_note),
                         dom);
    c.groups = std::move(results);
    return c;
  }
  Check c{fig, name, claim, with_domain_text(rule, dom)};
  c.domain = dom.spec();
  c.statistic = worst;
  c.threshold = tol;
  c.status = n_fail == 0 ? Status::pass : Status::fail;
  c.detail = fmt::format("{} groups, max(|r - 1| - 2 se) = {:.3f} at {}", used, worst, worst_label);
  if (n_fail) c.detail += fmt::format("; {} beyond the tolerance:{}", n_fail, failing);
  c.detail += out_note;
  c.groups = std::move(results);
  return c;
}

Check sign_check(const std::string& fig, const std::string& name, const std::string& claim, const Mean& m, int sign,
                 const std::string& why, const Domain& dom, double k) {
  const std::string rule = fmt::format("{} {:g} se ({})", sign > 0 ? "value >" : "value < -", k, why);
  if (const std::string o = dom.outside(); !o.empty()) return not_applicable(fig, name, claim, rule, o, dom);
  if (m.n == 0 || !std::isfinite(m.value) || !std::isfinite(m.se)) {
    return not_enough(fig, name, claim, rule, fmt::format("{} values", m.n), dom);
  }
  Check c{fig, name, claim, with_domain_text(rule, dom)};
  c.domain = dom.spec();
  c.statistic = m.value;
  c.threshold = k * m.se;
  c.status = static_cast<double>(sign) * m.value > k * m.se ? Status::pass : Status::fail;
  c.detail = fmt::format("{:.4g} +- {:.2g} from {} values", m.value, m.se, m.n);
  return c;
}

}  // namespace cgcm::figures

namespace cgcm::figures {

std::string skipped_msg(const std::string& id, const Selector& s, const std::string& extra) {
  return id + ": skipped: needs runs with " + s.describe() + extra;
}

Panel make_panel(const std::string& id, const std::string& title, const std::vector<CsvColumn>& cols,
                 const std::string& xlabel, const std::string& ylabel, bool logx, bool logy) {
  Panel p;
  p.id = id;
  p.title = title;
  p.data.title = title;
  p.data.columns.push_back({"series", "1"});
  for (const auto& c : cols) p.data.columns.push_back(c);
  p.xlabel = xlabel;
  p.ylabel = ylabel;
  p.logx = logx;
  p.logy = logy;
  return p;
}

Selector non_cohesive(std::optional<double> Fr, std::optional<double> phi) {
  Selector s;
  s.Fr_p = Fr;
  s.phi_mean = phi;
  s.Bo = 0.0;
  s.drag = "wen_yu";
  return s;
}

}  // namespace cgcm::figures

namespace cgcm::figures {

void vs_phi_panel(const Context& ctx, const Selector& sel, const VsPhiSpec& spec, FigureResult& res) {
  Panel p = make_panel(spec.id, spec.title,
                       {{"phi", "1"}, {"T_over_vt2", "1"}, {spec.yname, "1"}, {spec.yname + "_se", "1"}, {"model", "1"}},
                       "phi", spec.ylabel, false, true);
  p.data.meta.push_back("rows: " + spec.keep_text);
  std::vector<RatioGroup> groups;
  int k = 0;
  std::optional<closures::Parameters> pr0;
  for (const RunEntry* r : ctx.select(sel)) {
    const CsvTable* t = ctx.table(*r, sel.mesh_d, spec.file);
    if (!t) continue;
    const auto pr = r->params();
    if (!pr0) pr0 = pr;
    for (const auto& m : source_meta(*r, sel.mesh_d, spec.file, *t)) p.data.meta.push_back(m);
    // The bins' cell counts (collapse weights): the table's own, or its (phi, T) bins' div
    // bins (a table of fits); none when the table that holds them is missing.
    std::map<std::pair<long, long>, DivCounts> dc;
    const CsvTable* div_t = spec.count_from_div_bins ? ctx.table(*r, sel.mesh_d, "bins_phi_T_div.csv") : nullptr;
    if (div_t) dc = div_counts(*div_t);
    auto count_of = [&](std::size_t i) {
      if (!spec.count_from_div_bins) return count_at(*t, i);
      const auto it = dc.find({std::lround(at(*t, i, "i_phi")), std::lround(at(*t, i, "i_T"))});
      return it == dc.end() ? nan : it->second.all;
    };
    for (const auto& [g, rows] : group_rows(*t, "i_phi")) {
      RatioGroup rg;
      double sphi = 0.0;
      for (std::size_t i : rows) {
        const double phi = at(*t, i, "phi"), T = at(*t, i, "T");
        if (!spec.keep(phi, T, pr)) continue;
        const auto [v, se] = spec.value(*t, i);
        if (!std::isfinite(v)) continue;
        const double sc = spec.scale(phi, T, *r), m = spec.model(phi, pr);
        p.data.rows.push_back({static_cast<double>(k), phi, T / (r->c.v_t * r->c.v_t), v / sc, se / sc, m});
        rg.label = fmt::format("{} phi {:.3f}", r->name, phi);
        rg.r.push_back(v / sc / m);
        rg.se.push_back(se / sc / std::abs(m));
        rg.count.push_back(count_of(i));
        sphi += phi;
      }
      rg.phi = sphi / static_cast<double>(rg.r.size());  // the bin's mean phi: the domain test
      if (!rg.r.empty()) groups.push_back(std::move(rg));
    }
    p.series.push_back({false, "phi", spec.yname, spec.yname + "_se", static_cast<double>(k), run_label(*r), "points", -1});
    ++k;
  }
  if (k == 0) {
    res.skipped.push_back(skipped_msg(spec.id, sel));
    return;
  }
  p.curves = curve_table(spec.title + ": " + spec.model_label, {"phi", "1"}, {spec.yname, "1"});
  add_curve(*p.curves, 0, grid(0.02, 0.6, 120, false), [&](double f) { return spec.model(f, *pr0); });
  p.series.push_back({true, "phi", spec.yname, "", 0, spec.model_label, spec.model_style, 0});
  Domain dom;
  dom.rows = spec.keep_text;
  dom.exclude_slugs(ctx, ctx.select(sel));
  res.checks.push_back(collapse_check(spec.id, spec.check_name, spec.claim, groups, spec.tol, spec.why, 3, dom));
  res.panels.push_back(std::move(p));
}

}  // namespace cgcm::figures

#include "closures/cohesive.hpp"

namespace cgcm::figures {

double cohesive_T(double phi, const closures::Parameters& p) {
  return std::abs(closures::cohesive_pressure(phi, 0.0, p) - closures::pressure(phi, 0.0, p)) /
         (p.rho_s * closures::pressure_factor(phi, p));
}

fs::path fields_dir(const RunEntry& r, double mesh_d) {
  const AnalysisDir* a = r.mesh(mesh_d);
  if (!a || !fs::is_directory(a->dir / "fields")) return {};
  std::vector<fs::path> c;
  for (const auto& e : fs::directory_iterator(a->dir / "fields")) {
    if (fs::exists(e.path() / "fields.pvd")) c.push_back(e.path());
  }
  std::sort(c.begin(), c.end());
  return c.empty() ? fs::path{} : c.front();
}

Selector cohesive(double bo) {
  Selector s;
  s.Fr_p = 65.0, s.phi_mean = 0.3, s.Bo = bo, s.drag = "wen_yu";
  return s;
}

}  // namespace cgcm::figures

namespace cgcm::figures {
std::vector<std::size_t> rows_where(const CsvTable& t, const std::string& key, long value) {
  std::vector<std::size_t> r;
  const std::size_t c = t.column(key);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    if (std::lround(t.rows[i][c]) == value) r.push_back(i);
  }
  return r;
}
}  // namespace cgcm::figures
