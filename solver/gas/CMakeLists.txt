# Gas phase and two-way gas-particle coupling (issue 4): volume-averaged gas on a periodic
# MAC grid (eqs. 2.13-2.14, §2.2 drive), FFT-preconditioned CG pressure solver,
# conservative particle <-> grid mapping. cgcm_gas does not depend on the DEM;
# cgcm_gas_dem is the adapter (dem_coupling.*) that runs the coupled loop with dem::System.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

add_library(cgcm_gas STATIC
  pressure_solver.cpp
  gas_solver.cpp
  coupling.cpp)
target_include_directories(cgcm_gas PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgcm_gas PUBLIC cgcm_physics PRIVATE PkgConfig::FFTW3)
target_compile_features(cgcm_gas PUBLIC cxx_std_20)
cgcm_warnings(cgcm_gas)

add_library(cgcm_gas_dem STATIC dem_coupling.cpp)
target_include_directories(cgcm_gas_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgcm_gas_dem PUBLIC cgcm_gas cgcm_dem)
target_compile_features(cgcm_gas_dem PUBLIC cxx_std_20)
cgcm_warnings(cgcm_gas_dem)
