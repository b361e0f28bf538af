// index.json, run selection, table cache, gnuplot scripts and the `cgcm figures` driver.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "closures/cohesive.hpp"
#include "figures/panels/figure.hpp"
#include "figures/panels/helpers.hpp"

#ifndef CGCM_RENDER_SCRIPT
#define CGCM_RENDER_SCRIPT ""
#endif

namespace cgcm::figures {

namespace {
std::string join(const std::vector<std::string>& parts, const char* sep) {
  std::string s;
  for (const auto& p : parts) s += (s.empty() ? "" : sep) + p;
  return s;
}
}  // namespace

// ---------------------------------------------------------------- selection
bool Selector::matches(const RunEntry& r) const {
  if (Fr_p && !(std::abs(r.c.Fr_p / *Fr_p - 1.0) <= 0.15)) return false;
  if (phi_mean && !(std::abs(r.c.phi_mean - *phi_mean) <= 0.02)) return false;
  if (Bo) {
    if (*Bo == 0.0 ? !(r.c.Bo < 1.0) : !(std::abs(r.c.Bo / *Bo - 1.0) <= 0.15)) return false;
  }
  if (drag && r.c.drag != *drag) return false;
  return r.mesh(mesh_d) != nullptr;
}

std::string Selector::describe() const {
  std::vector<std::string> parts;
  if (Fr_p) parts.push_back(fmt::format("Fr_p ~ {:g}", *Fr_p));
  if (phi_mean) parts.push_back(fmt::format("<phi> = {:g}", *phi_mean));
  if (Bo) parts.push_back(fmt::format("Bo* = {:g}", *Bo));
  if (drag) parts.push_back("drag " + *drag);
  parts.push_back(fmt::format("an analysis on the {:g} d mesh", mesh_d));
  return join(parts, ", ");
}

std::vector<const RunEntry*> Context::select(const Selector& s) const {
  std::vector<const RunEntry*> out;
  for (const auto& r : index_.runs) {
    if (s.matches(r)) out.push_back(&r);
  }
  const std::string what = s.describe();
  if (std::none_of(selections_.begin(), selections_.end(), [&](const auto& e) { return e.first == what; })) {
    std::vector<std::string> names;
    for (const RunEntry* r : out) names.push_back(r->name);
    selections_.emplace_back(what, std::move(names));
  }
  return out;
}

std::string Context::more_data_note() const {
  std::vector<std::string> missing, used;
  for (const auto& [what, names] : selections_) {
    if (names.empty()) missing.push_back(what);
    for (const std::string& n : names)
      if (std::find(used.begin(), used.end(), n) == used.end()) used.push_back(n);
  }
  const std::string bigger = index_.profile == "quick"        ? "the workstation profile's larger box or "
                             : index_.profile == "workstation" ? "the paper profile's larger box or "
                                                                 : "";
  std::vector<std::string> parts;
  if (!missing.empty()) parts.push_back("no run with " + join(missing, "; no run with ") + " in this profile");
  if (!used.empty())
    parts.push_back("too few samples from " + join(used, ", ") + ": " + bigger + "more snapshots would give more");
  return parts.empty() ? std::string(kNeedsMoreData) : " (this figure's data: " + join(parts, "; ") + ")";
}

Context::Source Context::first_table(const Selector& s, const std::string& file, double mesh_d) const {
  const auto runs = select(s);
  if (runs.empty()) return {};
  const CsvTable* t = table(*runs.front(), mesh_d, file);
  return t ? Source{runs.front(), t} : Source{};
}

const CsvTable* Context::table(const RunEntry& r, double mesh_d, const std::string& file) const {
  const AnalysisDir* a = r.mesh(mesh_d);
  if (!a) return nullptr;
  const fs::path path = a->dir / file;
  const std::string key = path.string();
  if (auto it = cache_.find(key); it != cache_.end()) return it->second.get();
  if (missing_.count(key)) return nullptr;
  if (!fs::exists(path)) {
    missing_[key] = true;
    return nullptr;
  }
  auto t = std::make_unique<CsvTable>(analysis::read_csv_table(path));
  const CsvTable* p = t.get();
  cache_[key] = std::move(t);
  return p;
}

// ---------------------------------------------------------------- plotting
namespace {

bool on_path(const std::string& exe) {
  if (exe.find('/') != std::string::npos) return fs::exists(exe);
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (!dir.empty() && fs::exists(fs::path(dir) / exe)) return true;
  }
  return false;
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("''") : std::string(1, ch);
  return q + "'";
}

std::string gnuplot_script(const Panel& p) {
  std::string s;
  s += "# gnuplot script written by cgcm figures; run in this folder: gnuplot " + p.id + ".gp\n";
  s += "set datafile separator ','\nset datafile missing 'nan'\n";
  s += "set terminal pngcairo size 900,650 noenhanced font ',11'\n";
  s += "set output " + quote(p.id + ".png") + "\n";
  s += "set title " + quote(p.title) + "\n";
  s += "set xlabel " + quote(p.xlabel) + "\nset ylabel " + quote(p.ylabel) + "\n";
  if (p.logx) s += "set logscale x\nset format x '10^{%L}'\nset format x '%g'\n";
  if (p.logy) s += "set logscale y\nset format y '%g'\n";
  s += "set key outside right top box\nset grid\nset bars small\n";
  std::vector<std::string> items;
  int order = 0;
  for (const PlotSeries& ps : p.series) {
    const CsvTable& t = ps.from_curves ? *p.curves : p.data;
    const std::string file = ps.from_curves ? p.id + "_curves.csv" : p.id + ".csv";
    const std::size_t cs = t.column("series") + 1, cx = t.column(ps.x) + 1, cy = t.column(ps.y) + 1;
    const std::string yexpr = std::isnan(ps.key)
                                  ? fmt::format("(column({}))", cy)
                                  : fmt::format("((abs(column({})-{})<0.5)?column({}):NaN)", cs, ps.key, cy);
    const int lc = ps.colour >= 0 ? ps.colour : (order % 8) + 1;
    ++order;
    std::string using_ = fmt::format("using (column({})):{}", cx, yexpr);
    std::string with;
    const bool pts = ps.style == "points" || ps.style == "open";
    if (ps.style == "palette") {
      using_ += fmt::format(":(column({}))", t.column(ps.yerr) + 1);
      with = "with points pt 5 ps 2.2 lc palette";
    } else if (pts && !ps.yerr.empty()) {
      using_ += fmt::format(":(column({}))", t.column(ps.yerr) + 1);
      with = fmt::format("with yerrorbars pt {} ps 1.1 lc {}", ps.style == "open" ? 6 : 7, lc);
    } else if (pts) {
      with = fmt::format("with points pt {} ps 1.1 lc {}", ps.style == "open" ? 6 : 7, lc);
    } else {
      const int dt = ps.style == "dashed" ? 2 : ps.style == "dotted" ? 3 : 1;
      with = fmt::format("with lines lw 2 dt {} lc {}", dt, lc);
    }
    items.push_back(quote(file) + " " + using_ + " " + with + " title " + quote(ps.label));
  }
  s += "plot ";
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", \\\n     " : "") + items[i];
  s += "\n";
  return s;
}

void write_checks_csv(const std::vector<Check>& checks, const fs::path& file) {
  std::ofstream os(file);
  auto q = [](const std::string& v) {
    std::string o = "\"";
    for (char ch : v) o += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return o + "\"";
  };
  os << "# cgcm figures --check: the figure-tolerance checks (status pass / fail / not enough data / not applicable; "
        "domain: where the claim is tested, helpers.hpp Domain::spec)\n";
  os << "figure,name,status,statistic,threshold,claim,tolerance,detail,domain\n";
  for (const Check& c : checks) {
    os << c.figure << ',' << c.name << ',' << status_name(c.status) << ',' << fmt::format("{:.6g}", c.statistic) << ','
       << fmt::format("{:.6g}", c.threshold) << ',' << q(c.claim) << ',' << q(c.tolerance) << ',' << q(c.detail)
       << ',' << q(c.domain) << '\n';
  }
  if (!os) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace

// ---------------------------------------------------------------- driver
namespace {

// What the PNG step can use on this machine: gnuplot for the plots, xvfb-run and
// render_snapshot.py for the renderings of .vti fields.
struct Tools {
  bool have_gnuplot = false, have_render = false;
  fs::path script;
};

Tools find_tools(const Options& opt, Summary& sum) {
  Tools t;
  t.have_gnuplot = opt.png && on_path(opt.gnuplot);
  t.script = opt.render_script.empty() ? fs::path(CGCM_RENDER_SCRIPT) : opt.render_script;
  t.have_render = opt.png && on_path("xvfb-run") && !t.script.empty() && fs::exists(t.script);
  if (opt.png && !t.have_gnuplot) sum.notes.push_back("no PNG plots: " + opt.gnuplot + " is not on PATH (the .gp scripts are written)");
  return t;
}

// A figure that throws is one failed check "built" (its message the detail), not the end of the run.
FigureResult build_figure(const FigureDef& def, const Context& ctx) {
  try {
    ctx.begin_figure();
    FigureResult res = def.build(ctx);
    const std::string note = ctx.more_data_note();
    for (Check& c : res.checks) {
      if (c.status == Status::not_enough_data && c.detail.ends_with(kNeedsMoreData))
        c.detail = c.detail.substr(0, c.detail.size() - kNeedsMoreData.size()) + note;
    }
    return res;
  } catch (const std::exception& e) {
    FigureResult res;
    Check c{fmt::format("fig{:02d}", def.number), "built", "the figure can be built from the tables", "no error"};
    c.status = Status::fail;
    c.detail = e.what();
    res.checks.push_back(c);
    return res;
  }
}

// A rendered panel (p.render): the note <id>.txt and, where the tools are there, <id>.png by
// render_snapshot.py under xvfb-run.
void render_panel(const Panel& p, const Context& ctx, const fs::path& out_dir, const Options& opt, const Tools& tools,
                  Summary& sum) {
  const fs::path png = out_dir / (p.id + ".png");
  std::ofstream note(out_dir / (p.id + ".txt"));
  // Paths in the note are relative (source: to the index's folder; PNG and log: beside
  // the note), so that a copied output folder does not name the machine that made it.
  note << p.title << "\n" << p.render->what << "\nsource: " << ctx.index().shown(p.render->fields_dir).string()
       << "\narray: " << p.render->array << "\n";
  const fs::path& script = tools.script;
  if (!tools.have_render) {
    const std::string why = !opt.png ? "--no-png" : script.empty() || !fs::exists(script)
                                                        ? "figures/render_snapshot.py not found"
                                                        : "xvfb-run is not on PATH";
    note << "not rendered: " << why << "\n";
    sum.notes.push_back(fmt::format("{}: not rendered ({}); {}", p.id, why, p.render->what));
  } else {
    const fs::path log = out_dir / (p.id + ".log");
    const std::string cmd =
        fmt::format("xvfb-run -a /usr/bin/python3 '{}' '{}' '{}' {} --array '{}' >> '{}' 2>&1", script.string(),
                    p.render->fields_dir.string(), png.string(), p.render->fields ? "--fields" : "",
                    p.render->array, log.string());
    // the exact command, machine paths and all, heads the log (which is not exported)
    std::ofstream(log) << "$ " << cmd << "\n";
    const int rc = std::system(cmd.c_str());
    note << "rendered by: " << script.filename().string() << (p.render->fields ? " --fields" : "") << " --array '"
         << p.render->array << "' under xvfb-run: " << png.filename().string() << ", log " << p.id
         << ".log\nexit status: " << rc << "\n";
    if (rc != 0 || !fs::exists(png)) {
      sum.notes.push_back(fmt::format("{}: render_snapshot.py failed (exit {}), see {}.log", p.id, rc, p.id));
    } else {
      sum.written.push_back(png.string());
    }
  }
  sum.written.push_back((out_dir / (p.id + ".txt")).string());
}

// A plotted panel: <id>.csv (+ _curves.csv) and, with PNGs, <id>.gp and by gnuplot <id>.png.
void plot_panel(const Panel& p, const fs::path& out_dir, const Options& opt, const Tools& tools, Summary& sum) {
  p.data.write(out_dir / (p.id + ".csv"));
  sum.written.push_back((out_dir / (p.id + ".csv")).string());
  if (p.curves) {
    p.curves->write(out_dir / (p.id + "_curves.csv"));
    sum.written.push_back((out_dir / (p.id + "_curves.csv")).string());
  }
  if (opt.png && p.series.empty()) {  // no rows to draw: no script gnuplot would refuse, no stale plot
    for (const char* ext : {".gp", ".png", ".gnuplot.log"}) fs::remove(out_dir / (p.id + ext));
    sum.notes.push_back(fmt::format("{}: nothing to plot (no data rows; {}.csv written)", p.id, p.id));
  } else if (opt.png) {
    std::ofstream gp(out_dir / (p.id + ".gp"));
    gp << gnuplot_script(p);
    gp.close();
    if (tools.have_gnuplot) {
      const std::string cmd = fmt::format("cd '{}' && '{}' '{}.gp' > '{}.gnuplot.log' 2>&1", out_dir.string(),
                                          opt.gnuplot, p.id, p.id);
      const int rc = std::system(cmd.c_str());
      if (rc != 0) {
        sum.notes.push_back(fmt::format("{}: gnuplot failed (exit {}), see {}.gnuplot.log", p.id, rc, p.id));
      } else {
        fs::remove(out_dir / (p.id + ".gnuplot.log"));
        sum.written.push_back((out_dir / (p.id + ".png")).string());
      }
    }
  }
}

void count_statuses(Summary& sum) {
  for (const Check& c : sum.checks) {
    if (c.status == Status::pass) ++sum.n_pass;
    if (c.status == Status::fail) ++sum.n_fail;
    if (c.status == Status::not_enough_data) ++sum.n_not_enough;
    if (c.status == Status::not_applicable) ++sum.n_not_applicable;
  }
}

}  // namespace

Summary run_figures(const fs::path& index_json, const fs::path& out_dir, const Options& opt) {
  const Context ctx(load_index(index_json));
  fs::create_directories(out_dir);
  Summary sum;
  const Tools tools = find_tools(opt, sum);
  std::set<int> only(opt.only.begin(), opt.only.end());
  for (const FigureDef& def : registry()) {
    if (!only.empty() && !only.count(def.number)) continue;
    FigureResult res = build_figure(def, ctx);
    for (auto& s : res.skipped) sum.skipped.push_back(s);
    for (auto& s : res.notes) sum.notes.push_back(s);
    for (auto& c : res.checks) sum.checks.push_back(c);
    for (const Panel& p : res.panels) {
      if (p.render) {
        render_panel(p, ctx, out_dir, opt, tools, sum);
      } else {
        plot_panel(p, out_dir, opt, tools, sum);
      }
    }
  }
  count_statuses(sum);
  if (opt.check) write_checks_csv(sum.checks, out_dir / "checks.csv");
  return sum;
}

}  // namespace cgcm::figures
