#pragma once
// The index.json of a reproduce profile (reproduce/profiles/README.md): its runs, their
// physical case and where their cgcm-analyze tables are. One reader for everything that
// consumes a profile's output (`cgcm figures`, `cgcm fit`). Paths in the file are relative to
// the folder holding it, so that a copied or moved profile folder still reads (an absolute
// path, as older indexes hold, is taken as it is); never the current working directory.
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "closures/parameters.hpp"

namespace cgcm::profile {

namespace fs = std::filesystem;

struct Case {  // the physical case of a run (index.json "case", SI)
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double Fr_p = nan, phi_mean = nan, Bo = 0.0;
  std::string drag = "wen_yu", cohesion = "off";
  double d = nan, rho_p = nan, g = nan, v_t = nan, tau_st = nan, A_real = 0.0;
  double e_p = 0.9, mu_p = 0.5, mu_g = 1.8e-5, rho_g = 1.3;
};

struct AnalysisDir {
  double mesh_d = 3.0;
  fs::path dir;  // absolute: Index::base / the entry's "dir"
};

struct RunEntry {
  std::string name;
  Case c;
  nlohmann::json info;  // the run's `cgcm info --json`
  fs::path run_dir;     // absolute: Index::base / "run_dir"
  // run_dir relative to the index's folder: what outputs derived from the index print, so
  // that they do not depend on where the profile folder sits.
  fs::path run_dir_shown;
  std::vector<AnalysisDir> analysis;
  [[nodiscard]] const AnalysisDir* mesh(double mesh_d) const;  // nullptr: not analysed on that mesh
  // Closure parameters of this run (Table 1 material, Table 2 coefficients as defaults).
  [[nodiscard]] closures::Parameters params() const;
  // F_coh^max [N]: info.characteristic.F_coh_max when present, else the closures' eq. (3.25).
  [[nodiscard]] double F_coh_max() const;
};

struct Index {
  fs::path file, base;  // absolute; paths in the file are relative to base
  std::string profile;
  std::vector<RunEntry> runs;
  // p relative to base (lexically), for printing; p itself when no relative form exists.
  [[nodiscard]] fs::path shown(const fs::path& p) const;
};

// Required per run: case.{d, rho_p, g, e_p, mu_p, Bo, Fr_p, phi_mean, v_t} as numbers (the
// others have the defaults of Case). Throws std::runtime_error naming the file, the run and
// the key for a missing file, bad JSON, a missing key or a non-number.
[[nodiscard]] Index load_index(const fs::path& index_json);

}  // namespace cgcm::profile
