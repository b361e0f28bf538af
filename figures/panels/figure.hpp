#pragma once
// `cgcm figures`: the panels of figures 2-21 of Gu, Ozel, Kolehmainen & Sundaresan (J. Fluid
// Mech. 2019) regenerated from the cgcm-analyze tables of a profile's runs (index.json,
// reproduce/profiles/README.md), with the figure-tolerance checks of what the paper claims.
//
// One small definition per figure (figNN.cpp) builds Panels (a data table with standard
// errors, an optional model-curve table, a plot description) and Checks from a Context that
// selects runs by their physical case. README.md in this folder lists every figure.
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "closures/parameters.hpp"
#include "figures/analysis/csv_table.hpp"
#include "figures/profile_index/profile_index.hpp"

namespace cgcm::figures {

namespace fs = std::filesystem;
using analysis::CsvColumn;
using analysis::CsvTable;
inline constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------- index.json
// (figures/profile_index: one reader for cgcm figures and cgcm fit)
using profile::AnalysisDir;
using profile::Case;
using profile::Index;
using profile::load_index;
using profile::RunEntry;

// ---------------------------------------------------------------- run selection
struct Selector {
  std::optional<double> Fr_p;      // |Fr/Fr_p - 1| <= 0.15
  std::optional<double> phi_mean;  // |<phi> - phi_mean| <= 0.02
  std::optional<double> Bo;        // 0: Bo < 1; else |Bo/Bo* - 1| <= 0.15
  std::optional<std::string> drag;
  double mesh_d = 3.0;             // the run must have an analysis on this mesh
  [[nodiscard]] bool matches(const RunEntry& r) const;
  [[nodiscard]] std::string describe() const;  // "Fr_p ~ 65, <phi> = 0.1, Bo = 0, drag wen_yu, mesh 3 d"
};

// ---------------------------------------------------------------- checks
// not_applicable: the data lie outside the check's domain (the paper's regime, e.g. phi
// outside 0.1-0.6, or a cohesive run that is a static clump; Domain in helpers.hpp), so the
// claim is not tested here; the detail says why, with numbers. Never counts as a pass.
enum class Status { pass, fail, not_enough_data, not_applicable };
[[nodiscard]] const char* status_name(Status s);
// The end of a not_enough() detail, replaced after the figure is built by what would give the
// data: the cases missing from the profile, or more samples of the runs it used
// (Context::more_data_note).
inline constexpr std::string_view kNeedsMoreData = " (needs more data)";

// One group of a collapse check (a run's phi bin, a slip bin, ...): what the rule found for
// it. A documented deviation may name groups (expected_deviations.csv, column group), so
// that the groups it does not name stay guarded.
struct GroupResult {
  enum class Outcome { pass, fail, uninformative, outside_domain };
  std::string label;  // as the check's detail prints it: "Fr65_phi0.3 phi 0.593"
  double value = nan, se = nan;
  Outcome outcome = Outcome::uninformative;
};
[[nodiscard]] const char* outcome_name(GroupResult::Outcome o);

struct Check {
  Check() = default;
  Check(std::string fig, std::string id, std::string what, std::string rule)
      : figure(std::move(fig)), name(std::move(id)), claim(std::move(what)), tolerance(std::move(rule)) {}
  std::string figure;     // "fig03b"
  std::string name;       // short id, unique within the figure
  std::string claim;      // what the paper claims
  std::string tolerance;  // the rule, its numbers and why
  Status status = Status::not_enough_data;
  double statistic = nan;  // the measured number the rule is applied to
  double threshold = nan;  // its limit
  std::string detail;      // what was measured
  // The domain the claim is tested in, machine-readable (Domain::spec in helpers.hpp):
  // "phi=0.1:0.6;rows=T > 2 T_J(phi);runs=fluidized"; checks.csv column domain.
  std::string domain;
  std::vector<GroupResult> groups;  // collapse checks: every group, in order
};

// ---------------------------------------------------------------- panels
struct PlotSeries {
  bool from_curves = false;         // rows of the curve table instead of the data table
  std::string x, y, yerr;           // column names (yerr empty: none)
  double key = nan;                 // rows whose "series" column equals key (NaN: all rows)
  std::string label;
  std::string style = "points";     // points | open | lines | dashed | dotted
  int colour = -1;                  // gnuplot linecolor index (-1: the series' order)
};

struct Panel {
  std::string id;  // file stem: "fig03a"
  CsvTable data;   // first column "series" (integer key of the run / bin / branch)
  std::optional<CsvTable> curves;  // written as <id>_curves.csv
  std::string title, xlabel, ylabel;
  bool logx = false, logy = false;
  std::vector<PlotSeries> series;
  // Snapshot renderings (Figs. 4, 11): no data table; render_snapshot.py arguments.
  struct Render {
    fs::path fields_dir;  // a fields.pvd folder of cgcm-analyze (or a run dir with particles.pvd)
    std::string array;
    bool fields = true;
    std::string what;
  };
  std::optional<Render> render;
};

struct FigureResult {
  std::vector<Panel> panels;
  std::vector<Check> checks;
  std::vector<std::string> skipped;  // "fig02: skipped: needs runs with ..."
  std::vector<std::string> notes;    // what is drawn differently from the paper, and why
};

// Lazily read analysis tables, shared by the figure definitions.
class Context {
 public:
  explicit Context(Index index) : index_(std::move(index)) {}
  [[nodiscard]] const Index& index() const noexcept { return index_; }
  [[nodiscard]] std::vector<const RunEntry*> select(const Selector& s) const;
  // The table `file` (e.g. "pressure.csv") of run r on mesh mesh_d; nullptr if absent.
  [[nodiscard]] const CsvTable* table(const RunEntry& r, double mesh_d, const std::string& file) const;
  // The source of a one-run panel: the first run `s` selects and its table `file` (both
  // nullptr when there is no such run or it lacks the table).
  struct Source {
    const RunEntry* run = nullptr;
    const CsvTable* table = nullptr;
  };
  [[nodiscard]] Source first_table(const Selector& s, const std::string& file, double mesh_d = 3.0) const;

  // What a figure selected, from begin_figure() on: each selector once, with the runs it
  // matched. more_data_note() says what the figure's "not enough data" checks lack, for the
  // figure as a whole (its panels may use some of these only): the selected cases that are
  // not in the profile, and the runs that gave too few samples, with the bigger box that would
  // give more (quick -> workstation -> paper profile).
  void begin_figure() const { selections_.clear(); }
  [[nodiscard]] std::string more_data_note() const;

 private:
  Index index_;
  mutable std::vector<std::pair<std::string, std::vector<std::string>>> selections_;  // describe, run names
  mutable std::map<std::string, std::unique_ptr<CsvTable>> cache_;
  mutable std::map<std::string, bool> missing_;
};

struct FigureDef {
  int number;
  std::string title;
  std::function<FigureResult(const Context&)> build;
};
[[nodiscard]] const std::vector<FigureDef>& registry();

// ---------------------------------------------------------------- driver
struct Options {
  std::vector<int> only;  // empty: all
  bool check = false;
  bool png = true;
  std::string gnuplot = "gnuplot";  // looked up on PATH
  fs::path render_script;           // figures/render_snapshot.py (empty: the source tree's)
};
struct Summary {
  std::vector<Check> checks;
  std::vector<std::string> written, skipped, notes;
  std::size_t n_pass = 0, n_fail = 0, n_not_enough = 0, n_not_applicable = 0;
};
// Builds every selected figure, writes DIR/figNN<p>.csv (+ _curves.csv, .gp, .png) and,
// with check, DIR/checks.csv. Throws std::runtime_error for an unreadable index.
[[nodiscard]] Summary run_figures(const fs::path& index_json, const fs::path& out_dir, const Options& opt);

}  // namespace cgcm::figures
