#pragma once
// What a scene will simulate and what it will cost: the characteristic quantities of
// Table 1 for its particles and gas, the contact and time-step limits, particle and cell
// counts, and an estimate of the run's wall time (cost_model.hpp). Printed by `cgcm info SCENE`.

#include <nlohmann/json.hpp>
#include <string>

#include "solver/scene/scene.hpp"

namespace cgcm::app {

[[nodiscard]] nlohmann::json scene_info_json(const scene::Scene& s);
[[nodiscard]] std::string scene_info_text(const scene::Scene& s);

}  // namespace cgcm::app
