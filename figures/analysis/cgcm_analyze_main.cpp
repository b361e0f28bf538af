// cgcm-analyze RUN_DIR... [--mesh 3] [--out DIR]: per-cell fields of every snapshot of the
// runs (.vti), the binned tables and the extracted p, mu_b, mu_s, J_0, J_u (CSV). Formulas
// and choices: figures/analysis/README.md.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fmt/format.h>
#include <string>
#include <vector>

#include "figures/analysis/analyze.hpp"

int main(int argc, char** argv) {
  using namespace cgcm::analysis;
  CLI::App app{"cgcm-analyze: coarse-grained fields, binning and extraction from cgcm snapshots (Gu et al. 2019, sec. 3)"};
  std::vector<std::string> runs;
  std::string out = "analysis";
  std::string relative_to;
  std::string mapping = "divided", pairs = "half_half";
  bool no_vti = false;
  AnalysisOptions opt;
  app.add_option("runs", runs, "run directories (with hdf5/snapshot_*.h5) or snapshot files")->required();
  app.add_option("--mesh", opt.cells_per_d, "mapping cell size in particle diameters")->capture_default_str();
  app.add_option("--out", out, "output directory")->capture_default_str();
  app.add_option("--diameter", opt.diameter, "particle diameter d [m] (default: mean of the first snapshot)");
  app.add_option("--mapping", mapping, "particle -> cell mapping: divided | centre")
      ->check(CLI::IsMember({"divided", "centre"}))
      ->capture_default_str();
  app.add_option("--pairs", pairs, "pair virial split: half_half | same_cell_only")
      ->check(CLI::IsMember({"half_half", "same_cell_only"}))
      ->capture_default_str();
  app.add_option("--min-count", opt.min_count, "drop bins with fewer samples (appendix D)")->capture_default_str();
  app.add_option("--phi-bins", opt.phi_bins, "number of phi bins on [0, 0.63)")->capture_default_str();
  app.add_option("--T-bins-per-decade", opt.T_bins_per_decade)->capture_default_str();
  app.add_option("--div-bins", opt.div_bins, "odd number of div u_s bins")->capture_default_str();
  app.add_option("--div-max", opt.div_max, "half-width of the div u_s axis [1/s] (0: 2.5 rms)")->capture_default_str();
  app.add_option("--t-min", opt.t_min, "leave out snapshots before this time [s] (the warm-up)")->capture_default_str();
  app.add_flag("--no-vti", no_vti, "do not write the per-cell .vti files");
  app.add_option("--relative-to", relative_to,
                 "directory the run paths of the '# runs:' header are written relative to (default: the current "
                 "directory; reproduce/profile.py gives the profile's index folder)");
  app.add_flag("--overwrite", opt.overwrite_foreign, "replace .vti files written for another run");
  CLI11_PARSE(app, argc, argv);
  opt.fields.mapping = mapping == "centre" ? Mapping::centre : Mapping::divided;
  opt.fields.pair_split = pairs == "same_cell_only" ? PairSplit::same_cell_only : PairSplit::half_half;
  try {
    std::vector<std::filesystem::path> dirs(runs.begin(), runs.end());
    const std::filesystem::path out_dir(out);
    std::optional<std::filesystem::path> vti;
    if (!no_vti) vti = out_dir / "fields";
    const AnalysisResult r = analyze_runs(dirs, opt, vti);
    write_tables(r, out_dir, relative_to);
    fmt::print("cgcm-analyze: {} runs, {} snapshots, mesh {}x{}x{} (h = {:.4g} m = {:.3g} d), {} samples, "
               "{} cells skipped\n",
               r.runs.size(), r.n_snapshots, r.mesh_n[0], r.mesh_n[1], r.mesh_n[2], r.mesh_spacing[0],
               r.mesh_spacing[0] / r.diameter, r.n_samples, r.cells_skipped);
    fmt::print("  bins (phi,T): {} kept, {} dropped; (phi,T,div): {} kept, {} dropped{}\n", r.phi_T.bins.size(),
               r.phi_T.dropped.size(), r.phi_T_div.bins.size(), r.phi_T_div.dropped.size(),
               r.phi_T_slip ? fmt::format("; (phi,T,u_slip): {} kept", r.phi_T_slip->bins.size()) : std::string{});
    for (const DivGroup& g : r.div_groups) {
      if (!g.has_p) continue;
      fmt::print("  phi = {:.3f}  T = {:.3e} m^2/s^2  p = {:.4g} +- {:.2g} Pa  p/(rho_s phi T) = {:.3f} +- {:.3f}  "
                 "(n = {}, {} snapshots)\n",
                 g.phi, g.T, g.p.value, g.p.se, g.p_over_rho_phi_T.value, g.p_over_rho_phi_T.se, g.p.count,
                 g.p.n_snapshots);
    }
    fmt::print("  tables in {}\n", out_dir.string());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cgcm-analyze: %s\n", e.what());
    return 1;
  }
  return 0;
}
