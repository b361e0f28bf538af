#include "figures/analysis/analyze.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "figures/analysis/csv_table.hpp"
#include "solver/io/vtk_series.hpp"

namespace cgcm::analysis {

namespace fs = std::filesystem;

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return nan;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

std::string run_label(std::size_t k, const fs::path& dir) {
  std::string base = fs::absolute(dir).lexically_normal().filename().string();
  if (base.empty()) base = fs::absolute(dir).lexically_normal().parent_path().filename().string();
  return fmt::format("run{}_{}", k, base);
}
}  // namespace

SnapshotStats snapshot_stats(const CellFields& f, const std::array<std::size_t, 3>& n_cells, std::size_t run,
                             double time, bool analysed) {
  SnapshotStats st;
  st.run = run;
  st.time = time;
  st.analysed = analysed;
  double s1 = 0.0, s2 = 0.0, mT = 0.0, m = 0.0, ms = 0.0, msl = 0.0, nz = 0.0, n = 0.0;
  for (std::size_t c = 0; c < f.n_cells; ++c) {
    s1 += f.phi[c];
    s2 += f.phi[c] * f.phi[c];
    if (f.mass[c] > 0.0) {
      mT += f.mass[c] * f.T[c];
      m += f.mass[c];
      if (std::isfinite(f.u_slip[c])) {
        msl += f.mass[c] * f.u_slip[c];
        ms += f.mass[c];
      }
    }
    if (f.count[c] > 0.0) {
      nz += f.count[c] * f.Z[c];
      n += f.count[c];
    }
  }
  const double nc = static_cast<double>(f.n_cells);
  st.phi_mean = s1 / nc;
  st.phi_std = std::sqrt(std::max(0.0, s2 / nc - st.phi_mean * st.phi_mean));
  st.T_mean = m > 0.0 ? mT / m : nan;
  st.u_slip_mean = ms > 0.0 ? msl / ms : nan;
  st.Z_mean = n > 0.0 ? nz / n : nan;
  const std::size_t per_layer = n_cells[0] * n_cells[1];
  if (per_layer > 0 && per_layer * n_cells[2] == f.n_cells) {
    double between = 0.0, densest = 0.0;
    for (std::size_t k = 0; k < n_cells[2]; ++k) {
      double sum = 0.0;
      for (std::size_t c = k * per_layer; c < (k + 1) * per_layer; ++c) sum += f.phi[c];
      const double layer = sum / static_cast<double>(per_layer);
      densest = std::max(densest, layer);
      between += (layer - st.phi_mean) * (layer - st.phi_mean);
    }
    const double var = st.phi_std * st.phi_std;
    st.phi_layer_max = densest;
    st.layer_share = var > 0.0 ? between / static_cast<double>(n_cells[2]) / var : nan;
  } else {
    st.phi_layer_max = st.layer_share = nan;
  }
  return st;
}

RunSource find_snapshots(const fs::path& run_dir) {
  RunSource src;
  src.dir = run_dir;
  if (fs::is_regular_file(run_dir)) {
    src.snapshots.push_back(run_dir);
    return src;
  }
  for (const fs::path& d : {run_dir / "hdf5", run_dir}) {
    if (!fs::is_directory(d)) continue;
    for (const auto& e : fs::directory_iterator(d)) {
      const std::string name = e.path().filename().string();
      if (e.is_regular_file() && name.starts_with("snapshot_") && name.ends_with(".h5")) src.snapshots.push_back(e.path());
    }
    if (!src.snapshots.empty()) break;
  }
  if (src.snapshots.empty()) throw std::runtime_error("no snapshot_*.h5 in " + run_dir.string() + " or its hdf5/");
  std::sort(src.snapshots.begin(), src.snapshots.end());
  return src;
}

std::vector<Vec3> gas_velocity(const io::Snapshot& snapshot, const MappingMesh& mesh) {
  std::vector<Vec3> u;
  if (!snapshot.gas || snapshot.gas->grid.n != mesh.n()) return u;
  for (const auto& f : snapshot.gas->fields) {
    if (f.name == "u_g" && f.components == 3 && f.values.size() == 3 * mesh.n_cells()) {
      u.resize(mesh.n_cells());
      for (std::size_t c = 0; c < u.size(); ++c) u[c] = {f.values[3 * c], f.values[3 * c + 1], f.values[3 * c + 2]};
    }
  }
  return u;
}

namespace {

// d [m]: options.diameter, or (0) the number-mean diameter of the first snapshot read.
double snapshot_diameter(const io::Snapshot& snap, const fs::path& file, const AnalysisOptions& options) {
  if (options.diameter != 0.0) return options.diameter;
  double sum = 0.0;
  for (double rad : snap.radius) sum += 2.0 * rad;
  if (snap.n_particles() == 0) throw std::runtime_error("empty snapshot " + file.string());
  return sum / static_cast<double>(snap.n_particles());
}

// Step 1, one run: the cell fields of each of its snapshots, the domain statistics of all of
// them (warm-up included), the samples and .vti fields of those at t >= t_min. Returns
// whether any snapshot carried a gas velocity on the mapping mesh (u_slip, Fig. 6).
bool analyse_run(AnalysisResult& res, std::size_t r, const std::optional<fs::path>& vti_dir,
                 std::vector<Sample>& samples) {
  const AnalysisOptions& options = res.options;
  bool any_gas = false;
  std::optional<io::VtkSeries> series;
  for (const auto& file : res.runs[r].snapshots) {
    const io::Snapshot snap = io::read_snapshot(file);
    const bool analysed = snap.time >= options.t_min;
    if (!analysed) ++res.n_snapshots_skipped;
    if (res.diameter == 0.0) res.diameter = snapshot_diameter(snap, file, options);
    const MappingMesh mesh(snap.box_length, options.cells_per_d * res.diameter);
    res.mesh_n = res.runs[r].mesh_n = mesh.n();
    res.mesh_spacing = res.runs[r].mesh_spacing = mesh.spacing();
    const std::vector<Vec3> ug = gas_velocity(snap, mesh);
    any_gas = any_gas || !ug.empty();
    const CellFields f = compute_cell_fields(snap, mesh, options.fields, ug);
    res.series.push_back(snapshot_stats(f, mesh.n(), r, snap.time, analysed));
    if (!analysed) continue;
    res.pairs_dropped += f.pairs_dropped;
    res.interpolation_fallbacks += f.particles_interpolation_fallback;
    append_samples(f, res.n_snapshots, samples, &res.cells_skipped);
    res.analysed_series.push_back(res.series.size() - 1);
    ++res.n_snapshots;
    if (vti_dir) {
      if (!series) series.emplace(*vti_dir / run_label(r, res.runs[r].dir), snap.run.run_id, options.overwrite_foreign);
      const FieldArrays arrays = field_arrays(f);
      const auto views = arrays.views();
      series->write_fields(mesh.grid(), views, snap.time, snap.step);
    }
  }
  return any_gas;
}

// Step 2, the T axis: logarithmic, between the 0.5 % and 99.5 % quantiles of the pooled
// T > 0, T_bins_per_decade bins a decade (at least one).
Axis temperature_axis(const std::vector<double>& Ts, const AnalysisOptions& options) {
  double T_lo = quantile(Ts, 0.005), T_hi = quantile(Ts, 0.995);
  if (!(T_hi > T_lo)) T_hi = 2.0 * T_lo;
  const double decades = std::log10(T_hi / T_lo);
  const auto nT = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::ceil(decades * static_cast<double>(options.T_bins_per_decade))));
  return Axis{Q::T, T_lo, T_hi * (1.0 + 1e-12), nT, true};
}

// Step 2, the div u_s axis: symmetric about 0, half-width div_max (0: 2.5 x the rms).
Axis divergence_axis(const std::vector<double>& divs, const AnalysisOptions& options) {
  double div_max = options.div_max;
  if (div_max == 0.0) {
    double ss = 0.0;
    for (double d : divs) ss += d * d;
    div_max = divs.empty() ? 1.0 : 2.5 * std::sqrt(ss / static_cast<double>(divs.size()));
    if (!(div_max > 0.0)) div_max = 1.0;
  }
  return Axis{Q::div_u, -div_max, div_max, options.div_bins, false};
}

// Steps 2-3: the axes from the pooled samples, the three binnings (appendix D), the div u_s
// groups (p, mu_b, J; sections 3.1.1-3.1.4) and the shear points (eq. 3.9).
void bin_and_extract(AnalysisResult& res, const std::vector<Sample>& samples, bool any_gas) {
  const AnalysisOptions& options = res.options;
  std::vector<double> Ts, divs, slips;
  for (const Sample& s : samples) {
    if (s[Q::T] > 0.0) Ts.push_back(s[Q::T]);
    if (std::isfinite(s[Q::div_u])) divs.push_back(s[Q::div_u]);
    if (std::isfinite(s[Q::u_slip])) slips.push_back(s[Q::u_slip]);
  }
  if (Ts.empty()) throw std::runtime_error("analyze_runs: no cell with T > 0");
  const Axis phi_axis{Q::phi, options.phi_lo, options.phi_hi, options.phi_bins, false};
  const Axis T_axis = temperature_axis(Ts, options);
  const Axis div_axis = divergence_axis(divs, options);

  const std::vector<Axis> a2{phi_axis, T_axis};
  const std::vector<Axis> a3{phi_axis, T_axis, div_axis};
  res.phi_T = bin_samples(samples, a2, options.min_count);
  res.phi_T_div = bin_samples(samples, a3, options.min_count);
  if (any_gas && !slips.empty()) {
    const double smax = std::max(quantile(slips, 0.995), 1e-300);
    const std::vector<Axis> as{phi_axis, T_axis, Axis{Q::u_slip, 0.0, smax * (1.0 + 1e-12), options.u_slip_bins, false}};
    res.phi_T_slip = bin_samples(samples, as, options.min_count);
  }
  res.div_groups = extract_div_groups(res.phi_T_div);
  res.shear = extract_shear(res.phi_T);
}

}  // namespace

AnalysisResult analyze_runs(const std::vector<fs::path>& run_dirs, const AnalysisOptions& options,
                            const std::optional<fs::path>& vti_dir) {
  if (run_dirs.empty()) throw std::invalid_argument("analyze_runs: no run directory");
  if (options.div_bins == 0 || options.div_bins % 2 == 0) {
    throw std::invalid_argument("analyze_runs: div_bins must be odd (a bin centred on div u_s = 0)");
  }
  AnalysisResult res;
  res.options = options;
  for (const auto& d : run_dirs) res.runs.push_back(find_snapshots(d));

  std::vector<Sample> samples;
  bool any_gas = false;
  for (std::size_t r = 0; r < res.runs.size(); ++r) {
    const bool gas = analyse_run(res, r, vti_dir, samples);
    any_gas = any_gas || gas;
  }
  if (res.n_snapshots == 0) {
    throw std::runtime_error(fmt::format("analyze_runs: every one of the {} snapshots is before t_min = {:g} s",
                                         res.n_snapshots_skipped, options.t_min));
  }
  res.n_samples = samples.size();
  bin_and_extract(res, samples, any_gas);
  return res;
}

namespace {

// p relative to base, lexically (symbolic links are not resolved: the text must follow from
// the paths given, not from how this machine's file system is mounted).
fs::path relative_to(const fs::path& p, const fs::path& base) {
  fs::path b = fs::absolute(base).lexically_normal();
  if (!b.has_filename()) b = b.parent_path();  // "dir/": the trailing empty element is no component
  const fs::path rel = fs::absolute(p).lexically_normal().lexically_relative(b);
  return rel.empty() ? p : rel;
}

std::vector<std::string> meta_lines(const AnalysisResult& r, const fs::path& paths_base) {
  std::vector<std::string> m;
  std::string runs = "runs:";
  for (const auto& s : r.runs) {
    runs += fmt::format(" {} ({} snapshots, mesh {}x{}x{});", relative_to(s.dir, paths_base).string(),
                        s.snapshots.size(), s.mesh_n[0], s.mesh_n[1], s.mesh_n[2]);
  }
  m.push_back(runs);
  m.push_back(fmt::format("snapshots: {} in total (each one realisation; se = snapshot-to-snapshot s/sqrt(n)); "
                          "{} before t_min = {:g} s left out",
                          r.n_snapshots, r.n_snapshots_skipped, r.options.t_min));
  m.push_back(fmt::format("mesh (last run): {} x {} x {} cells of {:.6g} x {:.6g} x {:.6g} m ({:g} d requested, d = {:.6g} m), "
                          "mapping = {}, pairs = {}",
                          r.mesh_n[0], r.mesh_n[1], r.mesh_n[2], r.mesh_spacing[0], r.mesh_spacing[1],
                          r.mesh_spacing[2], r.options.cells_per_d, r.diameter,
                          r.options.fields.mapping == Mapping::divided ? "divided" : "centre",
                          r.options.fields.pair_split == PairSplit::half_half ? "half_half" : "same_cell_only"));
  m.push_back(fmt::format("samples: {} cells (skipped {} empty or without a valid gradient); min_count = {}",
                          r.n_samples, r.cells_skipped, r.options.min_count));
  return m;
}

// The head every table shares: its title, the analysis's "#" lines (meta_lines) and its
// columns; the writers below add their own "#" lines and the rows.
CsvTable table_head(std::string title, const std::vector<std::string>& meta, std::vector<CsvColumn> columns) {
  CsvTable csv;
  csv.title = std::move(title);
  csv.meta = meta;
  csv.columns = std::move(columns);
  return csv;
}

// Columns of a bin table: (index, lower, upper edge) per axis, count, n_snapshots, then the
// mean and se of every quantity.
std::vector<CsvColumn> bin_columns(const BinTable& t) {
  std::vector<CsvColumn> cols;
  for (const Axis& a : t.axes) {
    const std::string n(quantity_name(a.q)), u(quantity_unit(a.q));
    cols.push_back({"i_" + n, "1"});
    cols.push_back({n + "_lo", u});
    cols.push_back({n + "_hi", u});
  }
  cols.push_back({"count", "1"});
  cols.push_back({"n_snapshots", "1"});
  for (std::size_t k = 0; k < n_quantities; ++k) {
    const std::string n(quantity_name(static_cast<Q>(k))), u(quantity_unit(static_cast<Q>(k)));
    cols.push_back({n, u});
    cols.push_back({n + "_se", u});
  }
  return cols;
}

CsvTable bin_table_csv(const std::vector<std::string>& meta, const BinTable& t, const std::string& title,
                       const std::vector<Bin>& bins) {
  CsvTable csv = table_head(title, meta, bin_columns(t));
  csv.meta.push_back(fmt::format("bins kept: {}, dropped (count < {}): {}, samples outside the axes: {}",
                                 t.bins.size(), t.min_count, t.dropped.size(), t.samples_outside));
  for (const Bin& b : bins) {
    std::vector<double> row;
    for (std::size_t a = 0; a < t.axes.size(); ++a) {
      row.push_back(static_cast<double>(b.index[a]));
      row.push_back(t.axes[a].lower(b.index[a]));
      row.push_back(t.axes[a].upper(b.index[a]));
    }
    row.push_back(static_cast<double>(b.count));
    row.push_back(static_cast<double>(b.n_snapshots));
    for (std::size_t k = 0; k < n_quantities; ++k) {
      row.push_back(b.stat[k].mean);
      row.push_back(b.stat[k].se);
    }
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

// snapshot_series.csv: every snapshot, warm-up included, to judge the steady state.
void write_snapshot_series(const AnalysisResult& r, const std::vector<std::string>& meta, const fs::path& out) {
  CsvTable csv = table_head(
      "cgcm-analyze: domain statistics per snapshot (warm-up included: analysed = 0), to judge the steady state", meta,
      {{"run", "1"},
       {"time", "s"},
       {"analysed", "1"},
       {"phi_mean", "1"},
       {"phi_std", "1"},
       {"T_mean", "m^2/s^2"},
       {"u_slip_mean", "m/s"},
       {"Z_mean", "1"},
       {"phi_layer_max", "1"},
       {"layer_share", "1"}});
  for (const SnapshotStats& st : r.series) {
    csv.rows.push_back({static_cast<double>(st.run), st.time, st.analysed ? 1.0 : 0.0, st.phi_mean, st.phi_std,
                        st.T_mean, st.u_slip_mean, st.Z_mean, st.phi_layer_max, st.layer_share});
  }
  csv.write(out / "snapshot_series.csv");
}

// bins_phi_T.csv, bins_phi_T_div.csv and (gas-coupled runs) bins_phi_T_uslip.csv.
void write_bin_tables(const AnalysisResult& r, const std::vector<std::string>& meta, const fs::path& out) {
  bin_table_csv(meta, r.phi_T, "cgcm-analyze: bins (phi, T), mean of snapshot means and se", r.phi_T.bins)
      .write(out / "bins_phi_T.csv");
  bin_table_csv(meta, r.phi_T_div, "cgcm-analyze: bins (phi, T, div u_s)", r.phi_T_div.bins)
      .write(out / "bins_phi_T_div.csv");
  if (r.phi_T_slip) {
    bin_table_csv(meta, *r.phi_T_slip, "cgcm-analyze: bins (phi, T, u_slip)", r.phi_T_slip->bins)
        .write(out / "bins_phi_T_uslip.csv");
  }
}

// dropped_bins.csv: the bins of all three binnings left out for count < min_count (appendix D).
void write_dropped_bins(const AnalysisResult& r, const std::vector<std::string>& meta, const fs::path& out) {
  CsvTable csv = table_head(
      "cgcm-analyze: bins dropped for count < min_count (table 2 = (phi,T), 3 = (phi,T,div), 4 = (phi,T,u_slip))", meta,
      {{"table", "1"}, {"i_phi", "1"}, {"i_T", "1"}, {"i_3", "1"}, {"count", "1"}, {"n_snapshots", "1"}});
  auto add = [&](double id, const BinTable& t) {
    for (const Bin& b : t.dropped) {
      csv.rows.push_back({id, static_cast<double>(b.index[0]), static_cast<double>(b.index[1]),
                          b.index.size() > 2 ? static_cast<double>(b.index[2]) : nan, static_cast<double>(b.count),
                          static_cast<double>(b.n_snapshots)});
    }
  };
  add(2, r.phi_T);
  add(3, r.phi_T_div);
  if (r.phi_T_slip) add(4, *r.phi_T_slip);
  csv.write(out / "dropped_bins.csv");
}

// pressure.csv: p = (1/3) tr sigma in the div u_s bin holding 0 (section 3.1.1).
void write_pressure(const AnalysisResult& r, const std::vector<std::string>& meta, const fs::path& out) {
  CsvTable csv = table_head(
      "cgcm-analyze: pressure p = (1/3) tr sigma in the div u_s bin holding 0 (section 3.1.1)", meta,
      {{"i_phi", "1"},          {"i_T", "1"},       {"phi", "1"},
       {"T", "m^2/s^2"},        {"rho_s", "kg/m^3"}, {"count", "1"},
       {"n_snapshots", "1"},    {"p", "Pa"},        {"p_se", "Pa"},
       {"p_kin", "Pa"},         {"p_kin_se", "Pa"}, {"p_over_rho_s_T", "1"},
       {"p_over_rho_s_T_se", "1"}, {"p_over_rho_s_phi_T", "1"}, {"p_over_rho_s_phi_T_se", "1"}});
  for (const DivGroup& g : r.div_groups) {
    if (!g.has_p) continue;
    csv.rows.push_back({static_cast<double>(g.i_phi), static_cast<double>(g.i_T), g.phi, g.T, g.rho_s,
                        static_cast<double>(g.p.count), static_cast<double>(g.p.n_snapshots), g.p.value, g.p.se,
                        g.p_kin.value, g.p_kin.se, g.p_over_rho_T.value, g.p_over_rho_T.se, g.p_over_rho_phi_T.value,
                        g.p_over_rho_phi_T.se});
  }
  csv.write(out / "pressure.csv");
}

// pressure_per_snapshot.csv: the snapshot means behind every pressure.csv row, one line per
// (row, snapshot). Two analyses of the same snapshots (mapping meshes, Fig. 20 / appendix C)
// differ snapshot by snapshot far less than their snapshot-to-snapshot spread, so their
// difference needs the pairs, not the two se. Only what pressure.csv's p and p/(rho_s T) are
// made of (small: committed reference data carry it); the rest of a bin's snapshot means
// stays here.
void write_pressure_per_snapshot(const AnalysisResult& r, const std::vector<std::string>& meta, const fs::path& out) {
  CsvTable csv = table_head(
      "cgcm-analyze: pressure per snapshot, the snapshot means behind each pressure.csv row (i_phi, i_T)", meta,
      {{"snapshot", "1"}, {"run", "1"},   {"time", "s"}, {"i_phi", "1"},
       {"i_T", "1"},      {"count", "1"}, {"p", "Pa"},   {"rho_s_T", "Pa"}});
  csv.meta.push_back("per row of pressure.csv: count = sum of count, n_snapshots = number of lines, p = mean of p, "
                     "p_over_rho_s_T = mean of p / rho_s_T (the snapshot-to-snapshot mean and se of binning); "
                     "snapshot = realisation index (pooled over runs), run and time as in snapshot_series.csv");
  for (const DivGroup& g : r.div_groups) {
    if (!g.has_p) continue;
    for (const SnapshotPressure& s : g.p_snapshots) {
      double run = nan, time = nan;
      if (s.snapshot < r.analysed_series.size() && r.analysed_series[s.snapshot] < r.series.size()) {
        const SnapshotStats& st = r.series[r.analysed_series[s.snapshot]];
        run = static_cast<double>(st.run);
        time = st.time;
      }
      csv.rows.push_back({static_cast<double>(s.snapshot), run, time, static_cast<double>(g.i_phi),
                          static_cast<double>(g.i_T), static_cast<double>(s.count), s.p, s.rho_s_T});
    }
  }
  csv.write(out / "pressure_per_snapshot.csv");
}

// The columns and values of one LinearFit (intercept, slope, their se, n, chi^2, weighted).
std::vector<CsvColumn> fit_columns(const std::string& n, const std::string& u_i, const std::string& u_s) {
  return {{n + "_intercept", u_i}, {n + "_intercept_se", u_i}, {n + "_slope", u_s}, {n + "_slope_se", u_s},
          {n + "_n", "1"},         {n + "_chi2", "1"},         {n + "_weighted", "1"}};
}

void append_fit(const LinearFit& f, std::vector<double>& row) {
  row.insert(row.end(), {f.intercept, f.se_intercept, f.slope, f.se_slope, static_cast<double>(f.n), f.chi2,
                         f.weighted ? 1.0 : 0.0});
}

// The (phi, T) group columns that head bulk_viscosity.csv and pte_balance.csv, then the fits'.
std::vector<CsvColumn> group_columns(const std::vector<std::vector<CsvColumn>>& fits) {
  std::vector<CsvColumn> cols{{"i_phi", "1"}, {"i_T", "1"}, {"phi", "1"}, {"T", "m^2/s^2"}, {"rho_s", "kg/m^3"}};
  for (const auto& f : fits) cols.insert(cols.end(), f.begin(), f.end());
  return cols;
}

std::vector<double> group_row(const DivGroup& g) {
  return {static_cast<double>(g.i_phi), static_cast<double>(g.i_T), g.phi, g.T, g.rho_s};
}

// bulk_viscosity.csv: mu_b = slope of (1/3) tr sigma vs -div u_s (section 3.1.2).
void write_bulk_viscosity(const AnalysisResult& r, const std::vector<std::string>& meta, const fs::path& out) {
  CsvTable csv = table_head("cgcm-analyze: bulk viscosity mu_b = slope of (1/3) tr sigma vs -div u_s, compaction "
                            "(div < 0) and dilation (div > 0) separately, weighted least squares (section 3.1.2)",
                            meta,
                            group_columns({fit_columns("compaction", "Pa", "Pa s"), fit_columns("dilation", "Pa", "Pa s")}));
  for (const DivGroup& g : r.div_groups) {
    std::vector<double> row = group_row(g);
    append_fit(g.mu_b_compaction, row);
    append_fit(g.mu_b_dilation, row);
    csv.rows.push_back(std::move(row));
  }
  csv.write(out / "bulk_viscosity.csv");
}

// pte_balance.csv: -sigma:grad u_s = J_0 + J_u div u_s (section 3.1.4).
void write_pte_balance(const AnalysisResult& r, const std::vector<std::string>& meta, const fs::path& out) {
  CsvTable csv = table_head(
      "cgcm-analyze: -sigma:grad u_s = J_0 + J_u div u_s, J_0 = intercept, J_u = slope (section 3.1.4)", meta,
      group_columns({fit_columns("J", "W/m^3", "Pa")}));
  for (const DivGroup& g : r.div_groups) {
    std::vector<double> row = group_row(g);
    append_fit(g.J, row);
    csv.rows.push_back(std::move(row));
  }
  csv.write(out / "pte_balance.csv");
}

// shear_viscosity.csv: mu_s = <tau:2S>/<2S:2S> per snapshot (eq. 3.9), bins (phi, T), and the
// bin mean of the per-cell shear stress tau_s = mu_s,c gamma_dot_c.
void write_shear_viscosity(const AnalysisResult& r, const std::vector<std::string>& meta, const fs::path& out) {
  CsvTable csv = table_head(
      "cgcm-analyze: shear viscosity mu_s = <tau:2S>/<2S:2S> per snapshot (eq. 3.9), bins (phi, T)", meta,
      {{"i_phi", "1"},        {"i_T", "1"},           {"phi", "1"},
       {"T", "m^2/s^2"},      {"rho_s", "kg/m^3"},    {"gamma_dot", "1/s"},
       {"count", "1"},        {"n_snapshots", "1"},   {"mu_s", "Pa s"},
       {"mu_s_se", "Pa s"},   {"mu_s_cell", "Pa s"},  {"mu_s_cell_se", "Pa s"},
       {"p", "Pa"},           {"p_se", "Pa"},         {"production", "W/m^3"},
       {"production_se", "W/m^3"}, {"p_over_rho_s_T", "1"}, {"p_over_rho_s_T_se", "1"},
       {"tau_s", "Pa"},       {"tau_s_se", "Pa"},     {"tau_s_kin", "Pa"},
       {"tau_s_kin_se", "Pa"}, {"tau_s_gap", "Pa"},    {"tau_s_gap_se", "Pa"},
       {"gas_work", "W/m^3"}, {"gas_work_se", "W/m^3"}});
  for (const ShearPoint& s : r.shear) {
    csv.rows.push_back({static_cast<double>(s.i_phi), static_cast<double>(s.i_T), s.phi, s.T, s.rho_s, s.gamma_dot,
                        static_cast<double>(s.count), static_cast<double>(s.n_snapshots), s.mu_s.value, s.mu_s.se,
                        s.mu_s_cell.value, s.mu_s_cell.se, s.p.value, s.p.se, s.production.value, s.production.se,
                        s.p_over_rho_T.value, s.p_over_rho_T.se, s.tau_s.value, s.tau_s.se,
                        s.tau_s_kin.value, s.tau_s_kin.se, s.tau_s_gap.value, s.tau_s_gap.se,
                        s.gas_work.value, s.gas_work.se});
  }
  csv.write(out / "shear_viscosity.csv");
}

}  // namespace

void write_tables(const AnalysisResult& r, const fs::path& out, const fs::path& paths_relative_to) {
  fs::create_directories(out);
  const std::vector<std::string> meta =
      meta_lines(r, paths_relative_to.empty() ? fs::current_path() : paths_relative_to);
  write_snapshot_series(r, meta, out);
  write_bin_tables(r, meta, out);
  write_dropped_bins(r, meta, out);
  write_pressure(r, meta, out);
  write_pressure_per_snapshot(r, meta, out);
  write_bulk_viscosity(r, meta, out);
  write_pte_balance(r, meta, out);
  write_shear_viscosity(r, meta, out);
}

}  // namespace cgcm::analysis
