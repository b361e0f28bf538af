# MPI benchmarks (issue 15): plain MPI mains, run by hand under mpiexec (not by bench/run.sh,
# which runs the Google Benchmark executables):
#   OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 \
#     mpiexec -n 2 build/bench/bin/bench_hypre_pressure
add_executable(bench_hypre_pressure hypre_pressure_bench.cpp)
target_link_libraries(bench_hypre_pressure PRIVATE cgcm_hypre_pressure MPI::MPI_CXX)
cgcm_warnings(bench_hypre_pressure)
set_target_properties(bench_hypre_pressure PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench/bin)
