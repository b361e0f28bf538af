cmake_minimum_required(VERSION 3.25)
# C must be enabled or VTK's MPI lookup fails quietly (shared/notes/debian-deps.md).
project(cgcm VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Computationally generated constitutive models: CFD-DEM and closures (Gu et al., JFM 2019)")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(CgcmWarnings)   # cgcm_warnings(target): -Wall -Wextra ... on our code only
include(CgcmTesting)    # cgcm_add_gtest(name LABELS ... SOURCES ... LIBS ...)
include(CgcmSanitize)   # -DCGCM_SANITIZE=address,undefined (make test-sanitize)

# ---- dependencies (Debian 12 packages, installed by scripts/install-deps.sh)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(toml11 REQUIRED)
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode kinsol arkode)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(GTest REQUIRED CONFIG)
find_package(benchmark REQUIRED)

enable_testing()

add_subdirectory(closures)
add_subdirectory(solver)
add_subdirectory(figures)
add_subdirectory(reproduce)
add_subdirectory(tests)
# Benchmarks measure speed, which a sanitized build does not have.
if(NOT CGCM_SANITIZE)
  add_subdirectory(bench)
endif()
