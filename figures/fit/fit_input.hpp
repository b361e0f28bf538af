#pragma once
// What `cgcm fit` reads: the runs of an index.json (reproduce/profiles/README.md) and, per
// run, the cgcm-analyze tables of one mapping mesh, turned into weighted data points.
#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "figures/analysis/csv_table.hpp"

namespace cgcm::fit {

struct RunInfo {
  std::string name;
  // case: material, gravity (SI); F_coh_max from info.characteristic.F_coh_max [N]
  double d = 0.0, rho_p = 0.0, g = 0.0, e_p = 0.0, mu_p = 0.0, Bo = 0.0;
  double F_coh_max = std::numeric_limits<double>::quiet_NaN();
  bool cohesive = false;                 // Bo > 0
  std::filesystem::path tables;          // the analysis dir of the chosen mesh (absolute); empty if none
  std::string problem;                   // why `tables` is empty
};

struct FitInput {
  std::filesystem::path index_file;  // absolute
  std::string profile;               // index.json "profile"
  double mesh_d = 3.0;
  std::vector<RunInfo> runs;
};

// The runs of index.json as profile::load_index reads them (figures/profile_index; its errors
// name the file, run and key), plus F_coh^max, required for a cohesive run. A run without an analysis of mesh_d is kept with
// `problem` set (reported, not fatal).
[[nodiscard]] FitInput read_index(const std::filesystem::path& index_json, double mesh_d = 3.0);

// One row of a table, usable in a weighted fit.
struct Point {
  double phi = 0.0, T = 0.0, rho_s = 0.0, gamma_dot = std::numeric_limits<double>::quiet_NaN();
  double y = 0.0, se = 0.0;
  std::size_t run = 0;  // index into FitInput::runs
  std::size_t row = 0;  // row in that run's table
};

struct PointSet {
  std::vector<Point> points;
  std::size_t skipped_se = 0;      // se NaN, inf or <= 0
  std::size_t skipped_value = 0;   // y, phi or T not finite, or T <= 0
  std::size_t runs_used = 0;       // runs that contributed a point
  std::size_t runs_selected = 0;   // runs of the requested kind
  std::vector<std::string> problems;  // runs of the requested kind without the table
  std::string source;              // "table: y +- se (kind runs)"
  [[nodiscard]] std::size_t skipped() const noexcept { return skipped_se + skipped_value; }
};

// Rows of `table` (e.g. "pressure.csv") of every run with cohesive == `cohesive`: y = column
// y_col, se = column se_col, phi, T, rho_s (rho_p of the case where the column is NaN) and
// gamma_dot where the table has it. `require_gamma_dot` also skips rows without a finite,
// positive gamma_dot (counted as skipped_value).
[[nodiscard]] PointSet collect_points(const FitInput& in, bool cohesive, const std::string& table,
                                      const std::string& y_col, const std::string& se_col,
                                      bool require_gamma_dot = false);

}  // namespace cgcm::fit
