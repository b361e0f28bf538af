#pragma once
// The effective scene: a parsed scene (its --set overrides applied) written back as TOML
// that `cgcm run` accepts and that simulates the same run bit for bit. Canonical form, so
// that writing the parse of the output gives the output again (its hash is the scene's
// identity, whichever file and overrides it came from): top-level keys first, then the
// tables in the order the reader reads them, keys sorted within a table, numbers in their
// shortest form that reads back exactly, no comments.

#include <string>
#include <vector>
#include <toml.hpp>

namespace cgcm::scene {

[[nodiscard]] std::string canonical_scene_text(const toml::value& root);

// What differs between two scene texts, one line per key that is added, removed or has
// another value: "effects.cohesion: \"off\" -> \"modified\"" (a key absent on one side is
// "(default)" there). Keys starting with one of `ignore` ("name", "run.") are left out.
[[nodiscard]] std::vector<std::string> scene_differences(const std::string& a, const std::string& b,
                                                         const std::vector<std::string>& ignore = {});

}  // namespace cgcm::scene
