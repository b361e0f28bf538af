# Analysis pipeline (figures/analysis): per-cell fields, binning, least squares and
# extraction against hand calculations; one test on an actual `cgcm run`.
cgcm_add_gtest(test_analysis LABELS unit
  SOURCES mapping_mesh_test.cpp cell_fields_test.cpp binning_test.cpp slip_pipeline_test.cpp csv_table_test.cpp
    per_snapshot_test.cpp snapshot_stats_test.cpp
  LIBS cgcm_analysis)
target_compile_definitions(test_analysis PRIVATE CGCM_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}")

# Real snapshots: the test runs build/cgcm itself (a small granular gas) into its build dir.
cgcm_add_gtest(test_analysis_run LABELS unit SOURCES run_snapshot_test.cpp LIBS cgcm_analysis)
add_dependencies(test_analysis_run cgcm)
target_compile_definitions(test_analysis_run PRIVATE
  CGCM_EXE="$<TARGET_FILE:cgcm>"
  CGCM_SCENE_DIR="${PROJECT_SOURCE_DIR}/reproduce/scenes/dem"
  CGCM_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}")

# Figure-tolerance check (ctest -L figure), the Fig. 3(b) comparison on a homogeneous
# cooling granular gas: binned p / (rho_s T H(phi)) within 0.15 of 1, and the ideal-gas
# H = phi shown to fail the same check. ~30 s of one core.
cgcm_add_gtest(test_figure3b_granular_gas LABELS figure SOURCES cooling_gas_slow_test.cpp
  LIBS cgcm_analysis cgcm_closures TIMEOUT 900)
add_dependencies(test_figure3b_granular_gas cgcm)
target_compile_definitions(test_figure3b_granular_gas PRIVATE
  CGCM_EXE="$<TARGET_FILE:cgcm>"
  CGCM_SCENE_DIR="${PROJECT_SOURCE_DIR}/reproduce/scenes/dem"
  CGCM_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}")
