# MPI benchmarks (issue 15): plain MPI mains in build/bench/programs, run under mpiexec:
#   OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 \
#     mpiexec -n 2 build/bench/programs/bench_hypre_pressure
cgcm_add_bench_program(bench_hypre_pressure SOURCES hypre_pressure_bench.cpp LIBS cgcm_hypre_pressure MPI::MPI_CXX ${CMAKE_DL_LIBS})
set_target_properties(bench_hypre_pressure PROPERTIES ENABLE_EXPORTS ON)  # mpi_counter.hpp: catches libHYPRE's calls
# Ping-pong latency / bandwidth and allreduce time (inputs of bench/mpi/dem_model.py):
#   mpiexec -n 2 build/bench/programs/bench_pingpong
cgcm_add_bench_program(bench_pingpong SOURCES pingpong.cpp LIBS MPI::MPI_CXX)
# Collective HDF5 snapshot/checkpoint writes and the N -> M read of a decomposed granular gas:
#   mpiexec -n 2 build/bench/programs/bench_parallel_io [--nside 46] [--reps 5] [--dir DIR]
cgcm_add_bench_program(bench_parallel_io SOURCES parallel_io_bench.cpp LIBS cgcm_parallel_io MPI::MPI_CXX)
