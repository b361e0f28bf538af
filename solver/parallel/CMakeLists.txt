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

# The gas phase on a block per process (gas::Distribution): ghost layers, reductions and the
# hypre pressure solve behind the interface the gas and coupling libraries see.
add_library(cgcm_parallel_gas STATIC gas_distribution.cpp)
target_include_directories(cgcm_parallel_gas PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgcm_parallel_gas PUBLIC cgcm_hypre_pressure cgcm_parallel cgcm_gas MPI::MPI_CXX)
target_compile_features(cgcm_parallel_gas PUBLIC cxx_std_20)
cgcm_warnings(cgcm_parallel_gas)

# Parallel HDF5 snapshots and checkpoints of a decomposition (collective MPI-IO, one file
# per snapshot in the serial layout, N -> M restart): kept apart from cgcm_parallel, which
# needs neither HDF5 nor VTK.
# Also the VTK series of a decomposition (parallel_vtk.*: a piece per process, .pvtp /
# .pvti summaries), built on the serial VTK writers' objects (io::vtk_detail).
add_library(cgcm_parallel_io STATIC parallel_io.cpp parallel_vtk.cpp)
target_include_directories(cgcm_parallel_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgcm_parallel_io PUBLIC cgcm_parallel cgcm_io MPI::MPI_C
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOParallelXML)
target_compile_features(cgcm_parallel_io PUBLIC cxx_std_20)
cgcm_warnings(cgcm_parallel_io)
vtk_module_autoinit(TARGETS cgcm_parallel_io MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOParallelXML)

# A scene's Simulation over the decomposition (DEM with MpiHalo, gas with GasDistribution), and
# its initial particles built on rank 0 and scattered.
add_library(cgcm_parallel_simulation STATIC distributed_simulation.cpp initial_state.cpp)
target_include_directories(cgcm_parallel_simulation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgcm_parallel_simulation PUBLIC cgcm_parallel_gas cgcm_parallel_io cgcm_parallel cgcm_simulation MPI::MPI_CXX)
target_compile_features(cgcm_parallel_simulation PUBLIC cxx_std_20)
cgcm_warnings(cgcm_parallel_simulation)
