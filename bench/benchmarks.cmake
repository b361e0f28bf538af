# One line per benchmark executable (kept separate so areas can add theirs).
cgcm_add_benchmark(bench_closures SOURCES closures_bench.cpp LIBS cgcm_closures)
cgcm_add_benchmark(dem_granular_gas SOURCES dem_granular_gas.cpp LIBS cgcm_dem)
cgcm_add_benchmark(bench_gas_step SOURCES gas_step_bench.cpp LIBS cgcm_coupling)
cgcm_add_bench_program(dem_gas_scene SOURCES dem_gas_scene.cpp LIBS cgcm_parallel)
# A scene through Simulation, serial or distributed (bench/mpi_scaling.sh coupled); its MPI
# calls counted through the profiling interface (bench/mpi/mpi_counter.hpp: the exported
# definitions also catch libHYPRE's calls)
cgcm_add_bench_program(coupled_scene SOURCES coupled_scene.cpp LIBS cgcm_parallel_simulation ${CMAKE_DL_LIBS})
set_target_properties(coupled_scene PROPERTIES ENABLE_EXPORTS ON)
# A checkpoint's particles as a cgcm particle list and a LIGGGHTS data file (bench/dense_packing.sh)
cgcm_add_bench_program(checkpoint_particles SOURCES checkpoint_particles.cpp LIBS cgcm_io)
