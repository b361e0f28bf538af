# Scenes: TOML scene files -> validated Scene (and back: scene_writer). Nothing here builds
# or steps a system: that is solver/simulation.
#   table_reader   typed, strict reading of one TOML table (unknown keys, ranges, file:line)
#   scene_reader   parse_scene: the TOML and --set overrides -> the tables -> cross-table checks
#                  (gas_cells) -> the effective scene; read_scene, parse_recorded_scene
#   scene_tables   parse_scene's steps: one reader per table ([material], [gas], ... [run])
#   scene_writer   a Scene's canonical TOML (Scene::text, the effective scene)
# scene.hpp's defaults name the engines' own (solver/dem, solver/physics, solver/coupling/defaults.hpp).
add_library(cgcm_scene STATIC table_reader.cpp scene_reader.cpp scene_tables.cpp scene_writer.cpp)
target_include_directories(cgcm_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgcm_scene PUBLIC cgcm_dem cgcm_physics toml11::toml11 fmt::fmt)
cgcm_warnings(cgcm_scene)
