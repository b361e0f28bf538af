#pragma once
// `cgcm info [--json]`: the characteristic quantities of Table 1, computed (not copied),
// beside the printed values. With a scene (once scenes exist) it will describe that scene.

#include <nlohmann/json.hpp>
#include <string>

namespace CLI {
class App;
}

namespace cgcm::app {

[[nodiscard]] nlohmann::json table1_json();
[[nodiscard]] std::string table1_text();

void register_info_command(CLI::App& app);

}  // namespace cgcm::app
