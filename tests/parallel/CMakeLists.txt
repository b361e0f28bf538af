# Domain decomposition (issue 15): each body runs at 1, 2, 3 and 4 ranks (oversubscribed on
# a 2-core machine; 4 ranks make a 1 x 2 x 2 grid, with edge ghosts); label mpi, in the
# default test set.
cgcm_add_mpi_gtest(parallel_halo_test RANKS 1 2 3 4 SOURCES halo_test.cpp LIBS cgcm_parallel TIMEOUT 300)
cgcm_add_mpi_gtest(parallel_hypre_pressure_test RANKS 1 2 3 4 SOURCES hypre_pressure_test.cpp LIBS cgcm_hypre_pressure TIMEOUT 300)
cgcm_add_mpi_gtest(parallel_cell_halo_test RANKS 1 2 3 4 SOURCES cell_halo_test.cpp LIBS cgcm_parallel cgcm_coupling TIMEOUT 120)
# Load balance of a grid over a particle state (pure functions, no MPI needed)
cgcm_add_gtest(parallel_load_balance_test LABELS unit SOURCES load_balance_test.cpp LIBS cgcm_parallel)
