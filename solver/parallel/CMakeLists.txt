# Domain decomposition over Open MPI (issue 15): the processor grid, the DEM halo
# (migration, ghost swaps, reverse force sums, history hand-over) and the gas blocks' ghost
# layers (forward fill, reverse sum).
add_library(cgcm_parallel STATIC
  cell_halo.cpp
  decomposition.cpp
  load_balance.cpp
  mpi_halo.cpp)
target_include_directories(cgcm_parallel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgcm_parallel PUBLIC cgcm_dem MPI::MPI_CXX)
target_compile_features(cgcm_parallel PUBLIC cxx_std_20)
cgcm_warnings(cgcm_parallel)

# The distributed pressure solver (hypre Struct PCG + PFMG). hypre ships no CMake config or
# pkg-config file (shared/notes/debian-deps.md): find its header and library directly.
find_path(HYPRE_INCLUDE_DIR HYPRE_struct_ls.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY NAMES HYPRE REQUIRED)
add_library(cgcm_hypre_pressure STATIC hypre_pressure.cpp)
target_include_directories(cgcm_hypre_pressure PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(cgcm_hypre_pressure SYSTEM PUBLIC ${HYPRE_INCLUDE_DIR})
target_link_libraries(cgcm_hypre_pressure PUBLIC cgcm_parallel cgcm_gas ${HYPRE_LIBRARY} MPI::MPI_CXX)
target_compile_features(cgcm_hypre_pressure PUBLIC cxx_std_20)
cgcm_warnings(cgcm_hypre_pressure)
