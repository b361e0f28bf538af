#include "solver/app/decomposition_info.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "solver/parallel/decomposition.hpp"
#include "solver/scene/scene_reader.hpp"
#include "solver/simulation/system_builder.hpp"

namespace cgcm::app {

namespace {
// Doubles per remote ghost and DEM step: x, v, omega forward, force and torque back (mpi_halo.cpp).
constexpr double kHaloDoublesPerGhostStep = 9.0 + 6.0;
}  // namespace

nlohmann::json decomposition_json(const scene::Scene& s, int ranks) {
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
  std::array<int, 3> grid{};
  try {
    grid = parallel::choose_grid(ranks, box, cells);
    j["grid"] = grid;
    parallel::check_subdomains(grid, box, ghost, cells);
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
  std::array<double, 3> all{}, remote{};
  for (int d = 0; d < 3; ++d) {
    all[d] = 2.0 * ghost;
    remote[d] = grid[d] > 1 ? 2.0 * ghost : 0.0;
  }
  const double owned = density * volume(widest, {});
  const double ghosts = density * (volume(widest, all) - volume(widest, {}));
  const double from_others = density * (volume(widest, remote) - volume(widest, {}));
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
  if (s.effects.gas) {
    j["per_rank"]["gas_cells"] = block_cells;
    j["per_rank"]["gas_cell_count"] = static_cast<long long>(block_cells[0]) * block_cells[1] * block_cells[2];
  }
  return j;
}

std::string decomposition_text(const nlohmann::json& j) {
  std::string t = fmt::format("  decomposition  {} ranks", j["ranks"].get<int>());
  if (j.contains("grid"))
    t += fmt::format(" as {} x {} x {} (cut planes {})", j["grid"][0].get<int>(), j["grid"][1].get<int>(),
                     j["grid"][2].get<int>(), j["cut_planes"].get<std::string>());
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
  return t;
}

}  // namespace cgcm::app
