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
find_package(MPI REQUIRED COMPONENTS C CXX)
# HDF5: the Open MPI flavour (Debian libhdf5-openmpi-dev) for every target, so that one
# library writes the serial files and, collectively over MPI-IO, the one file per snapshot
# or checkpoint of a decomposed run (solver/parallel/parallel_io.hpp). Serial programs use
# it without mpirun: only the mpio file driver needs MPI initialised. The serial flavour is
# also installed (VTK depends on it) and must never be linked beside this one
# (shared/notes/debian-deps.md), hence the wrapper named outright rather than whichever h5pcc
# the alternatives system points to.
find_program(CGCM_HDF5_WRAPPER NAMES h5pcc.openmpi REQUIRED
             DOC "Open MPI flavour of the HDF5 C compiler wrapper (FindHDF5 reads its flags)")
# A build directory configured for the serial flavour caches its wrapper and library paths,
# which FindHDF5 would reuse: drop them once, so the libraries are looked up again.
if(DEFINED CACHE{HDF5_C_LIBRARY_hdf5} AND NOT HDF5_C_LIBRARY_hdf5 MATCHES "/openmpi/")
  get_property(_cgcm_cache DIRECTORY PROPERTY CACHE_VARIABLES)
  foreach(_v IN LISTS _cgcm_cache)
    if(_v MATCHES "^HDF5_")
      unset(${_v} CACHE)
    endif()
  endforeach()
endif()
set(HDF5_C_COMPILER_EXECUTABLE ${CGCM_HDF5_WRAPPER} CACHE FILEPATH "HDF5 C wrapper (Open MPI flavour)" FORCE)
set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL OR NOT HDF5_C_LIBRARY_hdf5 MATCHES "/openmpi/")
  message(FATAL_ERROR "cgcm needs the Open MPI flavour of HDF5 (libhdf5-openmpi-dev); found ${HDF5_C_LIBRARY_hdf5}")
endif()
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOParallelXML)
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
