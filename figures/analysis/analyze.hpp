#pragma once
// The analysis pipeline behind cgcm-analyze: all snapshots of one or more runs -> per-cell
// fields (optionally .vti files) -> pooled samples -> binnings (phi, T), (phi, T, div u_s),
// (phi, T, u_slip) -> extraction (extraction.hpp) -> CSV tables.
#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "figures/analysis/binning.hpp"
#include "figures/analysis/cell_fields.hpp"
#include "figures/analysis/extraction.hpp"

namespace cgcm::analysis {

struct AnalysisOptions {
  double cells_per_d = 3.0;   // mapping cell edge in particle diameters (appendix C)
  double diameter = 0.0;      // d [m]; 0: number-mean diameter of the first snapshot
  CellFieldOptions fields;
  std::size_t min_count = 100;  // appendix D
  // phi: uniform bins; the default 0.03 wide puts bin centres at 0.105, 0.195, 0.315,
  // 0.405, 0.465 (the values of figure 3a).
  double phi_lo = 0.0, phi_hi = 0.63;
  std::size_t phi_bins = 21;
  // T: logarithmic bins between the 0.5 % and 99.5 % quantiles of the pooled samples.
  std::size_t T_bins_per_decade = 5;
  // div u_s: an odd number of uniform bins, symmetric about 0, half-width `div_max`
  // (0: 2.5 x the rms of div u_s over the pooled samples).
  std::size_t div_bins = 9;
  double div_max = 0.0;
  // u_slip: uniform bins on [0, 99.5 % quantile].
  std::size_t u_slip_bins = 6;
  // Snapshots with time < t_min [s] are not analysed (the warm-up to a statistical steady
  // state; Gu et al. 2019 sec. 2.2: 10 tau_p^St).
  double t_min = 0.0;
  // .vti output: replace files of another run (cgcm_io refuses by default, e.g. when the
  // run directory was re-run since the last analysis into the same output).
  bool overwrite_foreign = false;
};

struct RunSource {
  std::filesystem::path dir;
  std::vector<std::filesystem::path> snapshots;  // sorted
  std::array<std::size_t, 3> mesh_n{};             // mapping mesh of its (last) snapshot
  std::array<double, 3> mesh_spacing{};
};

// RUN_DIR/hdf5/snapshot_*.h5, or RUN_DIR/snapshot_*.h5, or RUN_DIR itself if it is a file.
// Throws std::runtime_error when none is found.
[[nodiscard]] RunSource find_snapshots(const std::filesystem::path& run_dir);

// Domain statistics of one snapshot (warm-up snapshots included), to judge whether the run
// is at a statistical steady state before t_min (Gu et al. 2019 sec. 2.2: 10 tau_p^St).
struct SnapshotStats {
  std::size_t run = 0;
  double time = 0.0;                     // [s]
  bool analysed = false;                 // time >= t_min
  double phi_mean = 0.0, phi_std = 0.0;  // over cells (volume-weighted: equal cells)
  double T_mean = 0.0;                   // mass-weighted cell T [m^2/s^2]
  double u_slip_mean = 0.0;              // mass-weighted |u_g - u_s| [m/s] (NaN without gas)
  double Z_mean = 0.0;                   // particle-weighted coordination number
  // Horizontal layers (one cell thick, normal to z, the gravity axis of the fluidization
  // scenes): the mean phi of the densest layer, and the share of the cell phi variance that
  // lies between the layers' means. A slug, plugs spanning the cross-section, puts nearly
  // all of its variance between layers; clusters narrower than the box do not.
  double phi_layer_max = 0.0, layer_share = 0.0;
};

// `n`: the mesh's cells per direction (x fastest, MappingMesh::index).
[[nodiscard]] SnapshotStats snapshot_stats(const CellFields& f, const std::array<std::size_t, 3>& n, std::size_t run,
                                           double time, bool analysed);

struct AnalysisResult {
  AnalysisOptions options;
  std::vector<RunSource> runs;
  std::size_t n_snapshots = 0;
  std::size_t n_snapshots_skipped = 0;  // time < options.t_min
  std::vector<SnapshotStats> series;     // every snapshot read, in order
  // For realisation s (Sample::snapshot, 0 .. n_snapshots - 1): its entry in `series` (run,
  // time). May be empty for a hand-built result: time and run are then NaN in
  // pressure_per_snapshot.csv.
  std::vector<std::size_t> analysed_series;
  double diameter = 0.0;
  std::array<std::size_t, 3> mesh_n{};  // of the last snapshot read (per run: RunSource)
  std::array<double, 3> mesh_spacing{};
  std::size_t n_samples = 0, cells_skipped = 0;
  std::size_t pairs_dropped = 0, interpolation_fallbacks = 0;
  BinTable phi_T, phi_T_div;
  std::optional<BinTable> phi_T_slip;  // only when some snapshot carried a gas velocity
  std::vector<DivGroup> div_groups;
  std::vector<ShearPoint> shear;
};

// vti_dir: when given, the per-cell fields of every snapshot are written there as
// <run label>/fields.pvd + vtk/fields_<step>.vti (cgcm_io's VtkSeries).
[[nodiscard]] AnalysisResult analyze_runs(const std::vector<std::filesystem::path>& run_dirs,
                                          const AnalysisOptions& options,
                                          const std::optional<std::filesystem::path>& vti_dir = std::nullopt);

// The gas velocity of a snapshot on the mapping mesh (field "u_g" of Snapshot::gas on a grid
// of the same cell counts), empty when there is none.
[[nodiscard]] std::vector<Vec3> gas_velocity(const io::Snapshot& snapshot, const MappingMesh& mesh);

// snapshot_series.csv, bins_phi_T.csv, bins_phi_T_div.csv, bins_phi_T_uslip.csv, dropped_bins.csv, pressure.csv,
// pressure_per_snapshot.csv, bulk_viscosity.csv, pte_balance.csv, shear_viscosity.csv in out_dir. The "# runs:" header line
// names each run directory (or snapshot file) relative to paths_relative_to (empty: the
// current directory), so that tables copied elsewhere do not carry this machine's paths.
void write_tables(const AnalysisResult& result, const std::filesystem::path& out_dir,
                  const std::filesystem::path& paths_relative_to = {});

}  // namespace cgcm::analysis
