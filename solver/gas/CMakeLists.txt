# Gas phase (issue 4): volume-averaged gas on a periodic MAC grid (eqs. 2.13-2.14, §2.2
# drive) and its FFT-preconditioned CG pressure solver. No particles here: the coupling to
# them is solver/coupling.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

add_library(cgcm_gas STATIC
  pressure_solver.cpp
  gas_solver.cpp)
target_include_directories(cgcm_gas PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgcm_gas PUBLIC cgcm_physics PRIVATE PkgConfig::FFTW3)
target_compile_features(cgcm_gas PUBLIC cxx_std_20)
cgcm_warnings(cgcm_gas)
