cgcm_add_gtest(test_run LABELS unit SOURCES test_run.cpp LIBS cgcm_app)

# End to end with the real binary and real readers: a small gas-free scene run, opened
# with VTK's XML readers (python3-vtk9, as ParaView would), and Ctrl-C writing a checkpoint.
set(_scene ${PROJECT_SOURCE_DIR}/reproduce/scenes/dem/granular_gas_phi0.3.toml)
set(_out ${CMAKE_CURRENT_BINARY_DIR}/cli_run)
add_test(NAME cli.run_and_read_with_vtk
         COMMAND bash -c "rm -rf '${_out}' && '$<TARGET_FILE:cgcm>' run '${_scene}' --out '${_out}' --set run.duration=5e-4 --set run.snapshot_interval=2.5e-4 --quiet && /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/read_run_with_vtk.py' '${_out}'")
set_tests_properties(cli.run_and_read_with_vtk PROPERTIES LABELS unit)
set(_int ${CMAKE_CURRENT_BINARY_DIR}/cli_interrupt)
add_test(NAME cli.run_ctrl_c_writes_checkpoint
         COMMAND bash -c "rm -rf '${_int}'; timeout --preserve-status -s INT 2 '$<TARGET_FILE:cgcm>' run '${_scene}' --out '${_int}' --set run.duration=10 --quiet; rc=$?; test $rc -eq 130 && test -f '${_int}/checkpoint.h5' && grep -q '\"status\": \"interrupted\"' '${_int}/summary.json'")
set_tests_properties(cli.run_ctrl_c_writes_checkpoint PROPERTIES LABELS unit)
add_dependencies(test_run cgcm)
target_compile_definitions(test_run PRIVATE CGCM_EXE="$<TARGET_FILE:cgcm>")
# Every way a run ends, with its exit status and summary (finished, bad input, failed writes
# that keep earlier snapshots and the last checkpoint, diverged, interrupted).
add_test(NAME cli.run_exit_statuses
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/exit_status_test.sh $<TARGET_FILE:cgcm> $<TARGET_FILE:cgcm-analyze>
                 ${_scene} ${CMAKE_CURRENT_BINARY_DIR}/exit_statuses)
set_tests_properties(cli.run_exit_statuses PROPERTIES LABELS unit TIMEOUT 300)
# mpirun -n N cgcm run: a gas-fluidized scene on 2 processes against the serial run, its
# snapshots through cgcm-analyze, N -> M resume, a bad start (mpirun_test.sh).
add_test(NAME cli.run_under_mpirun
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpirun_test.sh $<TARGET_FILE:cgcm> $<TARGET_FILE:cgcm-analyze> ${MPIEXEC_EXECUTABLE}
                 ${PROJECT_SOURCE_DIR}/tests/reproduce/tiny_fluidization.toml ${CMAKE_CURRENT_BINARY_DIR}/cli_mpirun)
set_tests_properties(cli.run_under_mpirun PROPERTIES LABELS mpi PROCESSORS 2 TIMEOUT 300
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_mpi_yield_when_idle=1")
# mpirun -n N cgcm run of a Lees-Edwards scene: 2 processes against the serial run (budgets,
# image offset, /shear records, cgcm-analyze tables), stopped on 2 and resumed on 3, a serial
# checkpoint resumed on 2, the grid planned with x uncut (mpirun_shear_test.sh).
add_test(NAME cli.run_sheared_under_mpirun
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpirun_shear_test.sh $<TARGET_FILE:cgcm> $<TARGET_FILE:cgcm-analyze> ${MPIEXEC_EXECUTABLE}
                 ${PROJECT_SOURCE_DIR}/reproduce/scenes/shear/shear_phi0.3.toml ${CMAKE_CURRENT_BINARY_DIR}/cli_mpirun_shear)
set_tests_properties(cli.run_sheared_under_mpirun PROPERTIES LABELS mpi PROCESSORS 2 TIMEOUT 120
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_mpi_yield_when_idle=1")
# mpirun -n 2 cgcm run --max-steps K, then --resume on 2: the uninterrupted 2-process run bit
# for bit (gas-fluidized, after moving the cut planes, sheared), a resume on 3 to round-off
# (mpirun_exact_resume_test.sh).
add_test(NAME cli.exact_resume_under_mpirun
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpirun_exact_resume_test.sh $<TARGET_FILE:cgcm> ${MPIEXEC_EXECUTABLE}
                 ${PROJECT_SOURCE_DIR}/tests/reproduce/tiny_fluidization.toml
                 ${PROJECT_SOURCE_DIR}/reproduce/scenes/shear/shear_phi0.3.toml ${CMAKE_CURRENT_BINARY_DIR}/cli_mpirun_exact)
set_tests_properties(cli.exact_resume_under_mpirun PROPERTIES LABELS mpi PROCESSORS 2 TIMEOUT 120
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_mpi_yield_when_idle=1")
# cgcm info --ranks N --from RUN: the imbalance measured on a run's snapshots (even and
# z-balanced planes) is printed, and a directory without snapshots is a clear error.
set(_lb ${CMAKE_CURRENT_BINARY_DIR}/cli_load)
add_test(NAME cli.info_ranks_from_run
         COMMAND bash -c "rm -rf '${_lb}' && '$<TARGET_FILE:cgcm>' run '${_scene}' --out '${_lb}' --set run.duration=5e-4 --set run.snapshot_interval=2.5e-4 --quiet >/dev/null && '$<TARGET_FILE:cgcm>' info '${_scene}' --ranks 4 --from '${_lb}' | grep -q 'measured     2 snapshots' && ! '$<TARGET_FILE:cgcm>' info '${_scene}' --ranks 4 --from '${CMAKE_CURRENT_BINARY_DIR}' 2>/dev/null")
set_tests_properties(cli.info_ranks_from_run PROPERTIES LABELS unit)
