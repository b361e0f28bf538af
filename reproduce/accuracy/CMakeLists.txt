# What accuracy costs in time (issue 8): DEM time step, particle softening, modified
# cohesion, neighbour skin. Library cgcm_accuracy (also used by tests/accuracy) and the
# sweep driver cgcm-accuracy-cost; run.sh runs the sweeps and plots them.
add_library(cgcm_accuracy STATIC
  collision.cpp
  capture.cpp
  gas.cpp
  skin.cpp
  clusters.cpp
  sweep_timestep.cpp
  sweep_softening.cpp
  sweep_skin.cpp)
target_include_directories(cgcm_accuracy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgcm_accuracy PUBLIC cgcm_dem cgcm_physics cgcm_closures)
cgcm_warnings(cgcm_accuracy)

add_executable(cgcm-accuracy-cost main.cpp)
target_link_libraries(cgcm-accuracy-cost PRIVATE cgcm_accuracy CLI11::CLI11)
cgcm_warnings(cgcm-accuracy-cost)
