# cgcm_add_gtest(<name> LABELS <unit|physics|figure|mpi|slow>... SOURCES <files>... LIBS <targets>...
#                [TIMEOUT <s>] [WORKING_DIRECTORY <dir>])
# One GoogleTest executable; every TEST() in it becomes a ctest test carrying LABELS.
# The default `make test` set excludes the `slow` label.
include(GoogleTest)
function(cgcm_add_gtest name)
  cmake_parse_arguments(T "" "TIMEOUT;WORKING_DIRECTORY" "LABELS;SOURCES;LIBS" ${ARGN})
  if(NOT T_LABELS)
    message(FATAL_ERROR "cgcm_add_gtest(${name}): give LABELS (unit, physics, figure, mpi, slow)")
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  if(NOT T_WORKING_DIRECTORY)
    set(T_WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gmock)
  cgcm_warnings(${name})
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${T_WORKING_DIRECTORY}
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
endfunction()

# cgcm_add_mpi_gtest(<name> RANKS <n>... SOURCES <files>... LIBS <targets>... [TIMEOUT <s>])
# One GoogleTest executable with an MPI main (tests/parallel/mpi_main.cpp), run as one ctest
# test per rank count under mpiexec (Cabana's pattern: the test body is written once and
# registered per MPI size), labelled `mpi`. ctest's environment lets Open MPI run as root
# and oversubscribe the cores (shared/notes/debian-deps.md), as CI needs.
function(cgcm_add_mpi_gtest name)
  cmake_parse_arguments(T "" "TIMEOUT" "RANKS;SOURCES;LIBS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_executable(${name} ${T_SOURCES} ${PROJECT_SOURCE_DIR}/tests/parallel/mpi_main.cpp)
  target_link_libraries(${name} PRIVATE ${T_LIBS} MPI::MPI_CXX GTest::gtest GTest::gmock)
  cgcm_warnings(${name})
  foreach(n IN LISTS T_RANKS)
    add_test(NAME ${name}.np${n}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${n} ${MPIEXEC_PREFLAGS}
                     $<TARGET_FILE:${name}> ${MPIEXEC_POSTFLAGS})
    set_tests_properties(${name}.np${n} PROPERTIES
      LABELS mpi TIMEOUT ${T_TIMEOUT} PROCESSORS ${n}
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_mpi_yield_when_idle=1;OMPI_MCA_btl_vader_single_copy_mechanism=none")
  endforeach()
endfunction()
