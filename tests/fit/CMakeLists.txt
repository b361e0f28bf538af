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

# cgcm fit on the committed quick-profile tables (real simulation data, figures/reference/quick):
# runs to the end (it once stopped on a Lambert W domain error in a trial step of the yield
# fit), writes all 19 coefficients, and the best-determined one, alpha_mus_g, is a number.
set(CGCM_QUICK_REFERENCE_FIT ${PROJECT_SOURCE_DIR}/figures/reference/quick/index.json)
if(EXISTS ${CGCM_QUICK_REFERENCE_FIT})
  set(_fit_out ${CMAKE_CURRENT_BINARY_DIR}/reference_quick_fit)
  add_test(NAME fit.reference_quick
           COMMAND bash -c "rm -rf '${_fit_out}' && '$<TARGET_FILE:cgcm>' fit '${CGCM_QUICK_REFERENCE_FIT}' --out '${_fit_out}' > '${_fit_out}.txt' && test $(grep -vc '^#' '${_fit_out}/coefficients.csv') -eq 20 && grep -q '^alpha_mus_g,mu_s,[^,]*,fitted,[0-9]' '${_fit_out}/coefficients.csv'")
  set_tests_properties(fit.reference_quick PROPERTIES LABELS unit TIMEOUT 120)
endif()
