# Domain decomposition over Open MPI (issue 15): the processor grid and the DEM halo
# (migration, ghost swaps, reverse force sums, history hand-over).
add_library(cgcm_parallel STATIC
  decomposition.cpp
  mpi_halo.cpp)
target_include_directories(cgcm_parallel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgcm_parallel PUBLIC cgcm_dem MPI::MPI_CXX)
target_compile_features(cgcm_parallel PUBLIC cxx_std_20)
cgcm_warnings(cgcm_parallel)
