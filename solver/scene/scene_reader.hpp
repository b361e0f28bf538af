#pragma once
// Reading and validating a scene file (TOML). Every problem is a SceneError naming the
// file, line, key and allowed values; nothing is written anywhere by reading.
// parse_scene (scene_reader.cpp) reads the tables one by one (scene_tables.hpp: one reader
// per table, in the order of the checks), then checks what spans tables (the gas grid,
// gas_cells) and records the effective scene (scene_writer.hpp).

#include <array>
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

// The gas grid of a scene: n_k = L_k / h cells along each axis. Throws SceneError (at
// `where`, by default "FILE: [gas] cell_size") when the cells do not tile the box (n_k an
// integer >= 1 to 1e-9 n_k) or gas::Grid cannot index them (int per axis, 32-bit cell
// index). parse_scene calls it for every gas-coupled scene, so after reading it does not
// throw; Simulation and cgcm info take their grid from it.
[[nodiscard]] std::array<int, 3> gas_cells(const Scene& s, const std::string& where = {});

// Stokes relaxation time of the scene's particles in its gas, tau_p^St = rho_p d^2 / (18 mu_g).
[[nodiscard]] double stokes_time(const Scene& s) noexcept;

}  // namespace cgcm::scene
