# From a validated Scene to something that steps: the initial particles, the DEM system
# (materials, effects, cohesion constants) and, for a gas-coupled scene, the gas and the
# CFD-DEM step (Simulation).
add_library(cgcm_simulation STATIC
  initial_particles.cpp
  system_builder.cpp
  simulation.cpp
  gas_checkpoint.cpp
  run_start.cpp)
target_include_directories(cgcm_simulation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgcm_simulation PUBLIC cgcm_scene cgcm_coupling cgcm_io cgcm_dem cgcm_physics fmt::fmt nlohmann_json::nlohmann_json)
cgcm_warnings(cgcm_simulation)
