#include "solver/app/decomposition_info.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "solver/io/snapshot.hpp"
#include "solver/parallel/decomposition.hpp"
#include "solver/parallel/load_balance.hpp"
#include "solver/scene/scene_reader.hpp"
#include "solver/simulation/system_builder.hpp"

namespace cgcm::app {

namespace {
// Doubles per remote ghost and DEM step: x, v, omega forward, force and torque back (mpi_halo.cpp).
constexpr double kHaloDoublesPerGhostStep = 9.0 + 6.0;
}  // namespace

std::vector<std::filesystem::path> snapshot_files(const std::filesystem::path& from) {
  if (!std::filesystem::is_directory(from)) return {from};
  std::vector<std::filesystem::path> files;
  const auto dir = from / "hdf5";
  if (std::filesystem::is_directory(dir))
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".h5" && e.path().filename().string().rfind("snapshot_", 0) == 0)
        files.push_back(e.path());
  std::sort(files.begin(), files.end());  // zero-padded step numbers: name order is time order
  if (files.empty()) throw std::invalid_argument(from.string() + ": no hdf5/snapshot_*.h5 in this run directory");
  return files;
}

namespace {
// The measured imbalance over the snapshots: max/mean per process with the even planes and
// with the z planes balanced per snapshot (mean and largest over the snapshots).
nlohmann::json measured_load(const std::vector<std::filesystem::path>& files, const std::array<int, 3>& grid,
                             const Vec3& box, const std::array<int, 3>& cells, double ghost) {
  const parallel::Planes even = parallel::even_planes(grid, box, cells);
  double even_sum = 0, even_max = 0, bal_sum = 0, bal_max = 0;
  std::vector<double> last_planes;
  for (const auto& f : files) {
    const io::Snapshot snap = io::read_snapshot(f);
    const double e = parallel::load(even, snap.position).max_over_mean;
    const parallel::Planes b = parallel::balanced_planes(even, box, cells, 2, snap.position, ghost);
    const double q = parallel::load(b, snap.position).max_over_mean;
    even_sum += e, bal_sum += q;
    even_max = std::max(even_max, e), bal_max = std::max(bal_max, q);
    last_planes = b.at[2];
  }
  const auto n = static_cast<double>(files.size());
  for (double& z : last_planes) z /= box.z;
  return {{"snapshots", files.size()},
          {"even_planes", {{"max_over_mean_mean", even_sum / n}, {"max_over_mean_max", even_max}}},
          {"z_balanced", {{"max_over_mean_mean", bal_sum / n}, {"max_over_mean_max", bal_max},
                          {"last_planes_over_Lz", last_planes}}}};
}
}  // namespace

nlohmann::json decomposition_json(const scene::Scene& s, int ranks, const std::vector<std::filesystem::path>& snapshots) {
  if (ranks < 1) throw std::invalid_argument("--ranks must be at least 1");
  const dem::SystemConfig config = simulation::make_system_config(s);
  const Vec3 box = config.box.length;
  const double r_max = 0.5 * s.material.d;
  const double ghost = dem::System::ghost_range(config, r_max);
  const std::array<int, 3> cells = s.effects.gas ? scene::gas_cells(s) : std::array<int, 3>{0, 0, 0};
  nlohmann::json j;
  j["ranks"] = ranks;
  j["ghost_range_m"] = ghost;
  j["ghost_range_d"] = ghost / s.material.d;
  j["cut_planes"] = s.effects.gas ? "on gas cell faces" : "even";
  // a Lees-Edwards scene's grid leaves x, the flow direction, uncut (parallel::choose_grid)
  const bool sheared = config.box.shear_rate != 0.0;
  if (sheared) j["x_uncut"] = "Lees-Edwards shear";
  std::array<int, 3> grid{};
  try {
    grid = parallel::choose_grid(ranks, box, cells, sheared);
    j["grid"] = grid;
    parallel::check_subdomains(parallel::even_planes(grid, box, cells), box, ghost);
  } catch (const std::invalid_argument& e) {
    j["error"] = e.what();
    return j;
  }
  // the largest subdomain (the most loaded process of a uniform state) and the mean one
  std::array<double, 3> widest{}, mean{};
  std::array<int, 3> block_cells{1, 1, 1};
  for (int d = 0; d < 3; ++d) {
    mean[d] = box[d] / grid[d];
    widest[d] = mean[d];
    if (cells[d] > 0) {
      block_cells[d] = parallel::first_cell(1, cells[d], grid[d]);
      for (int k = 1; k < grid[d]; ++k)
        block_cells[d] = std::max(block_cells[d], parallel::first_cell(k + 1, cells[d], grid[d]) -
                                                      parallel::first_cell(k, cells[d], grid[d]));
      widest[d] = box[d] * block_cells[d] / cells[d];
    }
  }
  const double vp = std::numbers::pi * std::pow(s.material.d, 3) / 6.0;
  const double density = s.initial.phi / vp;  // particles per m^3 of a uniform state
  const auto volume = [](const std::array<double, 3>& w, const std::array<double, 3>& pad) {
    return (w[0] + pad[0]) * (w[1] + pad[1]) * (w[2] + pad[2]);
  };
  std::array<double, 3> all{};
  for (int d = 0; d < 3; ++d) all[d] = 2.0 * ghost;
  const double owned = density * volume(widest, {});
  const double ghosts = density * (volume(widest, all) - volume(widest, {}));
  // received from other ranks, in MpiHalo's swap order: the two slabs of a cut axis d span
  // the block padded by the ghosts of the axes before it (periodic images included)
  double from_others = 0.0;
  for (int d = 0; d < 3; ++d) {
    if (grid[d] == 1) continue;
    double slab = 2.0 * ghost;
    for (int e = 0; e < 3; ++e)
      if (e != d) slab *= widest[e] + (e < d ? 2.0 * ghost : 0.0);
    from_others += density * slab;
  }
  int cut_axes = 0;
  for (int d = 0; d < 3; ++d) cut_axes += grid[d] > 1 ? 1 : 0;
  j["subdomain_m"] = widest;
  j["subdomain_d"] = {widest[0] / s.material.d, widest[1] / s.material.d, widest[2] / s.material.d};
  j["per_rank"] = {{"particles_max", owned},
                   {"particles_mean", density * box[0] * box[1] * box[2] / ranks},
                   {"ghosts", ghosts},
                   {"ghosts_from_other_ranks", from_others},
                   {"messages_per_step", 4 * cut_axes},
                   {"allreduces_per_step", 1},
                   {"bytes_per_step", from_others * kHaloDoublesPerGhostStep * sizeof(double)}};
  if (!snapshots.empty()) j["measured_load"] = measured_load(snapshots, grid, box, cells, ghost);
  if (s.effects.gas) {
    j["per_rank"]["gas_cells"] = block_cells;
    j["per_rank"]["gas_cell_count"] = static_cast<long long>(block_cells[0]) * block_cells[1] * block_cells[2];
  }
  return j;
}

std::string decomposition_text(const nlohmann::json& j) {
  std::string t = fmt::format("  decomposition  {} ranks", j["ranks"].get<int>());
  if (j.contains("grid"))
    t += fmt::format(" as {} x {} x {} (cut planes {}{})", j["grid"][0].get<int>(), j["grid"][1].get<int>(),
                     j["grid"][2].get<int>(), j["cut_planes"].get<std::string>(),
                     j.contains("x_uncut") ? ", x uncut: the flow direction of the Lees-Edwards shear" : "");
  t += fmt::format(", ghost range {:.3g} d\n", j["ghost_range_d"].get<double>());
  if (j.contains("error")) return t + "    not possible: " + j["error"].get<std::string>() + "\n";
  const auto& r = j["per_rank"];
  const auto& sd = j["subdomain_d"];
  t += fmt::format("    per rank     subdomain {:.4g} x {:.4g} x {:.4g} d (the largest)", sd[0].get<double>(),
                   sd[1].get<double>(), sd[2].get<double>());
  if (r.contains("gas_cells"))
    t += fmt::format(", {} x {} x {} gas cells", r["gas_cells"][0].get<int>(), r["gas_cells"][1].get<int>(),
                     r["gas_cells"][2].get<int>());
  t += fmt::format("\n                 ~{:.3g} particles (mean {:.3g}), ~{:.3g} ghosts of which {:.3g} from other ranks\n",
                   r["particles_max"].get<double>(), r["particles_mean"].get<double>(), r["ghosts"].get<double>(),
                   r["ghosts_from_other_ranks"].get<double>());
  t += fmt::format("    per step     {} messages + {} allreduce, ~{:.3g} kB sent per rank "
                   "(uniform phi; clusters make the load uneven)\n",
                   r["messages_per_step"].get<int>(), r["allreduces_per_step"].get<int>(),
                   r["bytes_per_step"].get<double>() / 1e3);
  if (j.contains("measured_load")) {
    const auto& m = j["measured_load"];
    t += fmt::format("    measured     {} snapshots: largest / mean particles per rank {:.3g} (worst {:.3g}) with even "
                     "planes, {:.3g} (worst {:.3g}) with the z planes balanced per snapshot\n",
                     m["snapshots"].get<std::size_t>(), m["even_planes"]["max_over_mean_mean"].get<double>(),
                     m["even_planes"]["max_over_mean_max"].get<double>(),
                     m["z_balanced"]["max_over_mean_mean"].get<double>(),
                     m["z_balanced"]["max_over_mean_max"].get<double>());
  }
  return t;
}

}  // namespace cgcm::app
