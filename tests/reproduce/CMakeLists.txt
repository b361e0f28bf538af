# A Python test script of this folder: python3 SCRIPT FIRST_ARG WORK_DIR, with WORK_DIR its own
# folder in the build tree, registered as reproduce.NAME (label unit).
function(reproduce_script_test name script first_arg timeout)
  add_test(NAME reproduce.${name}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${first_arg} ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(reproduce.${name} PROPERTIES LABELS unit TIMEOUT ${timeout})
endfunction()

# reproduce/profile.py (the driver of `make reproduce`'s fluidization profiles) on a tiny
# two-run profile: plan and cost first, index.json contract, resume of kept/killed/changed
# runs, a malformed profile refused. ~10 s.
reproduce_script_test(profile_runner profile_test.py ${PROJECT_BINARY_DIR} 300)
# reproduce/profile.py --ranks N (the plan's ranks and wall time, a rank count the decomposition
# refuses, the launch command through a fake mpirun) and --slurm DIR (the batch scripts of a small
# profile and of the paper profile; their bodies run with fake srun / sbatch: fresh or --resume,
# resubmission on "stopped" / "interrupted"). No real MPI run. ~15 s.
reproduce_script_test(profile_ranks_slurm profile_ranks_test.py ${PROJECT_BINARY_DIR} 300)
# gnuplot's PNG terminal and headless VTK rendering under xvfb-run, as `make reproduce` uses them.
add_test(NAME reproduce.rendering_tools
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools_test.sh $<TARGET_FILE:cgcm>
                 ${PROJECT_SOURCE_DIR}/reproduce/scenes/dem/granular_gas_phi0.3.toml ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/rendering_tools)
set_tests_properties(reproduce.rendering_tools PROPERTIES LABELS unit TIMEOUT 120)

# The cost model of `cgcm info` (solver/app/cost_model.hpp) against the data it is calibrated
# on (bench/cost_model/quick_segments: CPU-timed steady-state segments of the quick runs): its
# coefficients are those bench/cost_model/calibrate.py fits, and cgcm info's estimate of each
# segment is within 30 % of its measured CPU time (numbers recorded in the data, not timed
# here).
add_test(NAME reproduce.cost_model_calibration
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/cost_model/calibrate.py
                 ${PROJECT_SOURCE_DIR}/bench/cost_model/quick_segments/index.json
                 --check ${PROJECT_SOURCE_DIR}/solver/app/cost_model.hpp --cgcm $<TARGET_FILE:cgcm>)
set_tests_properties(reproduce.cost_model_calibration PROPERTIES LABELS unit TIMEOUT 120)
# The same model on data it was not fitted to (bench/cost_model/workstation_segments: 24 d
# boxes, 10.6-32 k particles, Fr_p 19-799, measured in one session with the calibration
# data): cgcm info's estimate of each segment within 30 % of its measured CPU time, except the
# <phi> = 0.3 segments, whose flow state the model cannot know: the suspension and the two
# slugs are listed deviations (cost_model.hpp prints their factors with every estimate), and
# the test fails if one of them comes within 30 %, so the list stays current.
add_test(NAME reproduce.cost_model_validation
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/cost_model/calibrate.py
                 ${PROJECT_SOURCE_DIR}/bench/cost_model/workstation_segments/index.json --cgcm $<TARGET_FILE:cgcm>
                 --deviation workstation-segments/Fr19_phi0.3 --deviation workstation-segments/Fr65_phi0.3
                 --deviation workstation-segments/Fr799_phi0.3)
set_tests_properties(reproduce.cost_model_validation PROPERTIES LABELS unit TIMEOUT 120)

# The sheared-box checks (beyond the paper, reproduce/shear/run_shear.py) on the committed
# table figures/reference/shear/: every check passes, is not applicable (a shear-banded or arrested box)
# or is a listed deviation that still fails.
add_test(NAME reproduce.shear_reference_check
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/reproduce/shear/run_shear.py --check
                 ${PROJECT_SOURCE_DIR}/figures/reference/shear/shear_table.csv
                 --expect-deviations ${PROJECT_SOURCE_DIR}/figures/reference/shear/expected_deviations.csv)
set_tests_properties(reproduce.shear_reference_check PROPERTIES LABELS unit TIMEOUT 60)

# reproduce/compare_profiles.py and compare_realisations.py on copies of the quick reference
# scaled by known factors: no change against itself, the factor when scaled, the realisation
# mean and scatter of the factors (compare_profiles_test.py).
reproduce_script_test(compare_profiles compare_profiles_test.py ${PROJECT_SOURCE_DIR} 120)

# reproduce/snapshot_autocorrelation.py on built series of known lag-1 autocorrelation and on
# the committed quick reference, whose snapshots it finds uncorrelated (accuracy README 1c).
reproduce_script_test(snapshot_autocorrelation snapshot_autocorrelation_test.py ${PROJECT_SOURCE_DIR} 120)
