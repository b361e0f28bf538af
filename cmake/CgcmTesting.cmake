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
