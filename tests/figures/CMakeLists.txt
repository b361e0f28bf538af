# cgcm figures (figures/panels): framework, CSV/plot output and the CLI (label unit); the
# figure-tolerance checks on synthetic tables from correct and wrong closures (label figure).
add_library(cgcm_figures_synthetic STATIC synthetic.cpp)
target_link_libraries(cgcm_figures_synthetic PUBLIC cgcm_figures cgcm_analysis cgcm_closures nlohmann_json::nlohmann_json)
target_include_directories(cgcm_figures_synthetic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
cgcm_warnings(cgcm_figures_synthetic)

cgcm_add_gtest(test_figures LABELS unit SOURCES figures_test.cpp deviations_test.cpp fig20_paired_test.cpp count_weighting_test.cpp LIBS cgcm_figures_synthetic cgcm_app)
add_dependencies(test_figures cgcm)
target_compile_definitions(test_figures PRIVATE CGCM_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}" CGCM_EXE="$<TARGET_FILE:cgcm>")

cgcm_add_gtest(test_figure_checks LABELS figure SOURCES figure_checks_test.cpp LIBS cgcm_figures_synthetic)
target_compile_definitions(test_figure_checks PRIVATE CGCM_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}")

# The committed quick-profile tables (figures/reference/quick/, added by the lead engineer):
# `cgcm figures ... --check` must pass on them, except the deviations from the paper listed
# (with their reasons) in expected_deviations.csv beside them, which must still fail (strict).
# The workstation-profile tables committed so far (figures/reference/workstation/, case by
# case as they finish): the same rule with their own deviations list.
set(CGCM_WORKSTATION_REFERENCE ${PROJECT_SOURCE_DIR}/figures/reference/workstation/index.json)
if(EXISTS ${CGCM_WORKSTATION_REFERENCE})
  add_test(NAME figures.reference_workstation_check
           COMMAND $<TARGET_FILE:cgcm> figures ${CGCM_WORKSTATION_REFERENCE}
                   --out ${CMAKE_CURRENT_BINARY_DIR}/reference_workstation --check --no-png
                   --expect-deviations ${PROJECT_SOURCE_DIR}/figures/reference/workstation/expected_deviations.csv)
  set_tests_properties(figures.reference_workstation_check PROPERTIES LABELS figure TIMEOUT 600)
  # The perturbation test of the quick reference below, on these tables: p, mu_s, J and T are
  # caught; mu_b and sigma_zz are asserted undecided here, with the reason (perturbation_test.py).
  add_test(NAME figures.reference_workstation_perturbed
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/perturbation_test.py $<TARGET_FILE:cgcm>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/reference_workstation_perturbed workstation)
  set_tests_properties(figures.reference_workstation_perturbed PROPERTIES LABELS figure TIMEOUT 600)
endif()
set(CGCM_QUICK_REFERENCE ${PROJECT_SOURCE_DIR}/figures/reference/quick/index.json)
if(EXISTS ${CGCM_QUICK_REFERENCE})
  add_test(NAME figures.reference_quick_check
           COMMAND $<TARGET_FILE:cgcm> figures ${CGCM_QUICK_REFERENCE} --out ${CMAKE_CURRENT_BINARY_DIR}/reference_quick
                   --check --no-png --expect-deviations ${PROJECT_SOURCE_DIR}/figures/reference/quick/expected_deviations.csv)
  set_tests_properties(figures.reference_quick_check PROPERTIES LABELS figure TIMEOUT 600)
  # The same tables copied elsewhere and read from an unrelated working directory: paths in
  # index.json resolve against the index's folder, and the figure and fit outputs equal the
  # committed ones byte for byte (they name no path of the machine that wrote them).
  add_test(NAME figures.reference_quick_relocated
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reference_relocated_test.py relocated
                   $<TARGET_FILE:cgcm> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/reference_quick_relocated)
  set_tests_properties(figures.reference_quick_relocated PROPERTIES LABELS figure TIMEOUT 600)
  # The same tables with one Table 2 quantity (p, mu_s, mu_b, J, T, sigma_zz) multiplied by 1.5
  # or 0.67 in every table: --check with the committed deviation list must fail for each (a
  # deviation names only the groups that deviate); mu_b is asserted not detectable with the
  # quick data, with the reason (perturbation_test.py).
  add_test(NAME figures.reference_quick_perturbed
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/perturbation_test.py $<TARGET_FILE:cgcm>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/reference_quick_perturbed)
  set_tests_properties(figures.reference_quick_perturbed PROPERTIES LABELS figure TIMEOUT 600)
endif()
# No text file of the committed reference data holds an absolute path.
add_test(NAME figures.reference_no_absolute_paths
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reference_relocated_test.py scan ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR})
set_tests_properties(figures.reference_no_absolute_paths PROPERTIES LABELS unit TIMEOUT 60)
