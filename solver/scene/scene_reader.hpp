#pragma once
// Reading and validating a scene file (TOML). Every problem is a SceneError naming the
// file, line, key and allowed values; nothing is written anywhere by reading.

#include <filesystem>
#include <string>
#include <vector>

#include "solver/scene/scene.hpp"

namespace cgcm::scene {

// overrides: "table.key=value" (TOML value syntax: numbers, true/false, "strings",
// [arrays]), applied before validation; e.g. "material.d=150e-6", "effects.cohesion=\"plain\"".
[[nodiscard]] Scene read_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});
[[nodiscard]] Scene parse_scene(const std::string& text, const std::string& file_name,
                                const std::vector<std::string>& overrides = {});

// A scene recorded in a run's outputs (Scene::text, the effective scene; outputs of older
// versions hold the file followed by one "# --set key=value" line per override, which are
// applied again).
[[nodiscard]] Scene parse_recorded_scene(const std::string& recorded_text, const std::string& file_name);

// FNV-1a 64-bit hash (scene identity in outputs).
[[nodiscard]] std::uint64_t fnv1a(const std::string& text) noexcept;

// Stokes relaxation time of the scene's particles in its gas, tau_p^St = rho_p d^2 / (18 mu_g).
[[nodiscard]] double stokes_time(const Scene& s) noexcept;

}  // namespace cgcm::scene
