# Two-way gas-particle coupling (paper §2.1): particle <-> grid mapping and interpolation
# (two_way_coupling, kernel) on the gas side's ParticleView, and the CFD-DEM step with the
# DEM (cfd_dem_step: map -> gas step -> forces -> n DEM sub-steps).
add_library(cgcm_coupling STATIC
  two_way_coupling.cpp
  cfd_dem_step.cpp)
target_include_directories(cgcm_coupling PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgcm_coupling PUBLIC cgcm_gas cgcm_dem)
target_compile_features(cgcm_coupling PUBLIC cxx_std_20)
cgcm_warnings(cgcm_coupling)
