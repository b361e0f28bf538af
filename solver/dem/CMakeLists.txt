# DEM engine (issue 3): particles, periodic ghosts, neighbour list, Hertz-Mindlin + vdW
# pair laws composed at compile time, velocity-Verlet integration.
add_library(cgcm_dem STATIC
  neighbour_list.cpp
  system.cpp)
target_include_directories(cgcm_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgcm_dem PUBLIC cgcm_physics)
target_compile_features(cgcm_dem PUBLIC cxx_std_20)
cgcm_warnings(cgcm_dem)
# The lane kernel (force_kernel.hpp, solver/math/lanes.hpp) passes 32-byte vectors between
# inline functions only: GCC's note on their ABI across translation units does not apply.
target_compile_options(cgcm_dem PUBLIC $<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>)
# std::sqrt without errno (never read here): one sqrtsd, and in the AVX clone of the lane
# kernel one 256-bit vsqrtpd for four lanes (with errno GCC keeps a check and a call per lane)
target_compile_options(cgcm_dem PUBLIC $<$<CXX_COMPILER_ID:GNU>:-fno-math-errno>)
