# MPI benchmarks (issue 15): plain MPI mains in build/bench/programs, run under mpiexec:
#   OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 \
#     mpiexec -n 2 build/bench/programs/bench_hypre_pressure
cgcm_add_bench_program(bench_hypre_pressure SOURCES hypre_pressure_bench.cpp LIBS cgcm_hypre_pressure MPI::MPI_CXX)
# Ping-pong latency / bandwidth and allreduce time (inputs of bench/mpi/dem_model.py):
#   mpiexec -n 2 build/bench/programs/bench_pingpong
cgcm_add_bench_program(bench_pingpong SOURCES pingpong.cpp LIBS MPI::MPI_CXX)
