# Domain decomposition (issue 15): each body runs at 1, 2, 3 and 4 ranks (oversubscribed on
# a 2-core machine; 4 ranks make a 1 x 2 x 2 grid, with edge ghosts); label mpi, in the
# default test set.
cgcm_add_mpi_gtest(parallel_halo_test RANKS 1 2 3 4 SOURCES halo_test.cpp LIBS cgcm_parallel TIMEOUT 300)
cgcm_add_mpi_gtest(parallel_hypre_pressure_test RANKS 1 2 3 4 SOURCES hypre_pressure_test.cpp LIBS cgcm_hypre_pressure TIMEOUT 300)
cgcm_add_mpi_gtest(parallel_cell_halo_test RANKS 1 2 3 4 SOURCES cell_halo_test.cpp LIBS cgcm_parallel cgcm_coupling TIMEOUT 120)
cgcm_add_mpi_gtest(parallel_gas_block_test RANKS 1 2 3 4 SOURCES gas_block_test.cpp LIBS cgcm_parallel_gas cgcm_coupling TIMEOUT 300)
# Parallel HDF5 snapshots and checkpoints (N -> M restart) at 1, 2 and 3 ranks
cgcm_add_mpi_gtest(parallel_io_test RANKS 1 2 3 SOURCES parallel_io_test.cpp LIBS cgcm_parallel_io TIMEOUT 300)
cgcm_add_mpi_gtest(parallel_simulation_test RANKS 1 2 3 4 SOURCES simulation_test.cpp LIBS cgcm_parallel_simulation TIMEOUT 300)
target_compile_definitions(parallel_simulation_test PRIVATE CGCM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Load balance of a grid over a particle state (pure functions, no MPI needed)
cgcm_add_gtest(parallel_load_balance_test LABELS unit SOURCES load_balance_test.cpp LIBS cgcm_parallel)
# Lees-Edwards shear over the decomposition (x uncut): the sheared gas and a pair across the
# sliding face against the serial run, the /shear records and N -> M restart, at 1 to 4 ranks
# (4: a 1 x 2 x 2 grid, the sliding images relayed to the edge ghosts along y)
cgcm_add_mpi_gtest(parallel_shear_test RANKS 1 2 3 4 SOURCES shear_test.cpp LIBS cgcm_parallel_io TIMEOUT 120)
# Same-N restart bit for bit: a run's checkpoint with every process's exact state resumed on as
# many ranks (granular gas, gas-fluidized, sheared; at and between rebuilds; after moving the
# cut planes) equals the uninterrupted run byte for byte, at 1, 2 and 3 ranks
cgcm_add_mpi_gtest(parallel_exact_restart_test RANKS 1 2 3 SOURCES exact_restart_test.cpp LIBS cgcm_parallel_simulation TIMEOUT 300)
target_compile_definitions(parallel_exact_restart_test PRIVATE CGCM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
