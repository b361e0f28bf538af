# Pair-interaction and gas-particle physics shared by the DEM, the gas coupling and `cgcm info`:
# van der Waals laws (eqs. 2.8-2.12), drag laws (§2.1, appendix B), terminal velocity and
# the characteristic quantities of Table 1.
add_library(cgcm_physics STATIC
  drag.cpp
  terminal_velocity.cpp
  modified_cohesion.cpp
  characteristic_scales.cpp)
target_include_directories(cgcm_physics PUBLIC ${PROJECT_SOURCE_DIR})
# Boost.Math (header-only): TOMS 748 bracketed root finding in root_finding.hpp, a public header.
find_package(Boost 1.74 REQUIRED)
target_link_libraries(cgcm_physics PUBLIC Boost::headers)
target_compile_features(cgcm_physics PUBLIC cxx_std_20)
cgcm_warnings(cgcm_physics)
