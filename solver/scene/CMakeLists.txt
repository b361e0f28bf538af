# Scenes: TOML scene files -> validated Scene (and back: scene_writer). Nothing here builds
# or steps a system: that is solver/simulation.
add_library(cgcm_scene STATIC table_reader.cpp scene_reader.cpp scene_writer.cpp)
target_include_directories(cgcm_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgcm_scene PUBLIC cgcm_dem cgcm_physics toml11::toml11 fmt::fmt)
cgcm_warnings(cgcm_scene)
