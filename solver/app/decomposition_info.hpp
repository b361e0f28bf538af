#pragma once
// `cgcm info SCENE --ranks N`: how N MPI processes split the scene (parallel::choose_grid,
// with the cut planes on gas cell faces when the scene has a gas), whether the subdomains
// can serve the ghost range, and per process the load and halo traffic of a uniform state:
// owned particles, ghosts (and of them copies from other processes), gas cells, messages
// and bytes per DEM step. These are the per-process terms of the scaling model; a
// fluidized bed's clusters make the real load uneven. With snapshots (`--from RUN`), the
// imbalance is measured on them: the largest over the mean particle count per process, with
// the even planes and with the planes along gravity (z) moved to balance each snapshot
// (load_balance.hpp).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "solver/scene/scene.hpp"

namespace cgcm::app {

[[nodiscard]] nlohmann::json decomposition_json(const scene::Scene& s, int ranks,
                                               const std::vector<std::filesystem::path>& snapshots = {});
// The snapshot files of `from`: a run directory's hdf5/snapshot_*.h5 in time order, or one file.
[[nodiscard]] std::vector<std::filesystem::path> snapshot_files(const std::filesystem::path& from);
[[nodiscard]] std::string decomposition_text(const nlohmann::json& j);

}  // namespace cgcm::app
