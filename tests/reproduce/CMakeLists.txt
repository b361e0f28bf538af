# reproduce/profile.py (the driver of `make reproduce`'s fluidization profiles) on a tiny
# two-run profile: plan and cost first, index.json contract, resume of kept/killed/changed
# runs, a malformed profile refused. ~10 s.
add_test(NAME reproduce.profile_runner
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/profile_test.py ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/profile_runner)
set_tests_properties(reproduce.profile_runner PROPERTIES LABELS unit TIMEOUT 300)
