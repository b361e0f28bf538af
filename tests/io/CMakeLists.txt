# Output / input tests (issue 5, Output). All label unit, a few seconds in all.
set(_vtk_modules VTK::CommonCore VTK::CommonDataModel VTK::IOXML)

cgcm_add_gtest(io_snapshot_test LABELS unit SOURCES snapshot_test.cpp LIBS cgcm_io)
cgcm_add_gtest(io_checkpoint_test LABELS unit SOURCES checkpoint_test.cpp LIBS cgcm_io)
cgcm_add_gtest(io_corruption_test LABELS unit SOURCES corruption_test.cpp LIBS cgcm_io)
cgcm_add_gtest(io_restart_test LABELS physics SOURCES restart_test.cpp LIBS cgcm_io)
cgcm_add_gtest(io_run_output_test LABELS unit SOURCES run_output_test.cpp LIBS cgcm_io)
cgcm_add_gtest(io_vtk_test LABELS unit SOURCES vtk_test.cpp LIBS cgcm_io ${_vtk_modules})
vtk_module_autoinit(TARGETS io_vtk_test MODULES ${_vtk_modules})

# Readback through Debian's python3-vtk9 (pinned: another python may lack `vtk`).
add_executable(io_vtk_sample vtk_sample.cpp)
target_link_libraries(io_vtk_sample PRIVATE cgcm_io nlohmann_json::nlohmann_json)
cgcm_warnings(io_vtk_sample)
vtk_module_autoinit(TARGETS io_vtk_sample MODULES ${_vtk_modules})
add_test(NAME io_vtk_sample_write COMMAND io_vtk_sample ${CMAKE_CURRENT_BINARY_DIR}/vtk_sample)
set_tests_properties(io_vtk_sample_write PROPERTIES FIXTURES_SETUP io_vtk_sample LABELS unit TIMEOUT 60)
add_test(NAME io_vtk_python_readback
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/read_vtk.py ${CMAKE_CURRENT_BINARY_DIR}/vtk_sample)
set_tests_properties(io_vtk_python_readback PROPERTIES FIXTURES_REQUIRED io_vtk_sample LABELS unit TIMEOUT 60)

# Truncated and bit-flipped snapshots and checkpoints given to the real binaries:
# cgcm-analyze and cgcm run --resume exit with an error naming the file, never a signal,
# and a refused --resume leaves the run directory as it was.
add_test(NAME io_damaged_files_cli
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/damaged_files_cli.py $<TARGET_FILE:cgcm>
                 $<TARGET_FILE:cgcm-analyze> ${PROJECT_SOURCE_DIR}/reproduce/scenes/dem/granular_gas_phi0.3.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/damaged_files_cli)
set_tests_properties(io_damaged_files_cli PROPERTIES LABELS unit TIMEOUT 300)
