# Google Benchmark executables. `make bench` runs them all via bench/run.sh.
function(cgcm_add_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark)
  cgcm_warnings(${name})
  # every benchmark lands in build/bench/bin, which bench/run.sh runs
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench/bin)
  set_property(GLOBAL APPEND PROPERTY CGCM_BENCHMARKS ${name})
endfunction()

# Plain programs that scripts drive with their own arguments (bench/liggghts/compare.py,
# bench/mpi_scaling.sh): build/bench/programs, not run by bench/run.sh directly.
function(cgcm_add_bench_program name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS})
  cgcm_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench/programs)
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/benchmarks.cmake)
add_subdirectory(mpi)
