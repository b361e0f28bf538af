#pragma once
// `cgcm closures key=value ...`: every closure of Table 2 at one state, as one JSON object.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace cgcm::app {

// Evaluate the closures for the given key=value assignments. Throws std::invalid_argument
// naming the key and its allowed values for unknown keys, bad numbers and ranges.
[[nodiscard]] nlohmann::json closures_json(const std::vector<std::string>& assignments);

// The accepted keys with one-line descriptions, for --help.
[[nodiscard]] std::string closures_keys_help();

void register_closures_command(CLI::App& app);

}  // namespace cgcm::app
