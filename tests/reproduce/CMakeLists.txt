# reproduce/profile.py (the driver of `make reproduce`'s fluidization profiles) on a tiny
# two-run profile: plan and cost first, index.json contract, resume of kept/killed/changed
# runs, a malformed profile refused. ~10 s.
add_test(NAME reproduce.profile_runner
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/profile_test.py ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/profile_runner)
set_tests_properties(reproduce.profile_runner PROPERTIES LABELS unit TIMEOUT 300)
# gnuplot's PNG terminal and headless VTK rendering under xvfb-run, as `make reproduce` uses them.
add_test(NAME reproduce.rendering_tools
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools_test.sh $<TARGET_FILE:cgcm>
                 ${PROJECT_SOURCE_DIR}/reproduce/scenes/dem/granular_gas_phi0.3.toml ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/rendering_tools)
set_tests_properties(reproduce.rendering_tools PROPERTIES LABELS unit TIMEOUT 120)
