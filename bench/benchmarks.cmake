# One line per benchmark executable (kept separate so areas can add theirs).
cgcm_add_benchmark(bench_closures SOURCES closures_bench.cpp LIBS cgcm_closures)
cgcm_add_benchmark(bench_gas_step SOURCES gas_step_bench.cpp LIBS cgcm_gas)
