#pragma once
// `cgcm info SCENE --ranks N`: how N MPI processes split the scene (parallel::choose_grid,
// with the cut planes on gas cell faces when the scene has a gas), whether the subdomains
// can serve the ghost range, and per process the load and halo traffic of a uniform state:
// owned particles, ghosts (and of them copies from other processes), gas cells, messages
// and bytes per DEM step. These are the per-process terms of the scaling model; a
// fluidized bed's clusters make the real load uneven (bench/mpi_scaling.sh measures it).
#include <nlohmann/json.hpp>
#include <string>

#include "solver/scene/scene.hpp"

namespace cgcm::app {

[[nodiscard]] nlohmann::json decomposition_json(const scene::Scene& s, int ranks);
[[nodiscard]] std::string decomposition_text(const nlohmann::json& j);

}  // namespace cgcm::app
