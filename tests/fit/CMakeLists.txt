# cgcm fit (figures/fit): least squares, Student t, regime split, and the Table 2 fits on
# synthetic binned tables generated from the closures with known coefficients; the `cgcm
# fit` command end to end.
cgcm_add_gtest(test_fit LABELS unit
  SOURCES students_t_test.cpp least_squares_test.cpp regimes_test.cpp table2_fit_test.cpp
  LIBS cgcm_fit)
target_compile_definitions(test_fit PRIVATE CGCM_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}")

cgcm_add_gtest(test_fit_cli LABELS unit SOURCES cli_test.cpp LIBS cgcm_fit)
add_dependencies(test_fit_cli cgcm)
target_compile_definitions(test_fit_cli PRIVATE CGCM_EXE="$<TARGET_FILE:cgcm>" CGCM_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}")
