# DEM engine (issue 3): particles, periodic ghosts, neighbour list, Hertz-Mindlin + vdW
# pair laws composed at compile time, velocity-Verlet integration.
add_library(cgcm_dem STATIC
  neighbour_list.cpp
  system.cpp)
target_include_directories(cgcm_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgcm_dem PUBLIC cgcm_physics)
target_compile_features(cgcm_dem PUBLIC cxx_std_20)
cgcm_warnings(cgcm_dem)
