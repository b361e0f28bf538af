cgcm_add_gtest(test_app LABELS unit SOURCES test_closures_command.cpp test_info_command.cpp test_scene_info.cpp test_decomposition_info.cpp LIBS cgcm_app)
target_compile_definitions(test_app PRIVATE CGCM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The installed command itself: exit status and output of a user's first calls.
add_test(NAME cli.closures_prints_json
         COMMAND $<TARGET_FILE:cgcm> closures phi=0.3 T=1e-3 divu=0 gammadot=10 A=1e-18)
set_tests_properties(cli.closures_prints_json PROPERTIES LABELS unit
                     PASS_REGULAR_EXPRESSION "\"tau_y\": [0-9.e+-]+")
add_test(NAME cli.closures_unknown_key_fails COMMAND $<TARGET_FILE:cgcm> closures phy=0.3)
set_tests_properties(cli.closures_unknown_key_fails PROPERTIES LABELS unit WILL_FAIL TRUE)
add_test(NAME cli.info_lists_table1 COMMAND $<TARGET_FILE:cgcm> info)
set_tests_properties(cli.info_lists_table1 PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "d300_g9.81")
add_test(NAME cli.info_json COMMAND $<TARGET_FILE:cgcm> info --json)
set_tests_properties(cli.info_json PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "\"modified_cohesion\"")
add_test(NAME cli.info_scene COMMAND $<TARGET_FILE:cgcm> info ${PROJECT_SOURCE_DIR}/reproduce/scenes/dem/granular_gas_phi0.3.toml)
set_tests_properties(cli.info_scene PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "time step +dt = ")
add_test(NAME cli.info_scene_bad_override_fails
         COMMAND $<TARGET_FILE:cgcm> info ${PROJECT_SOURCE_DIR}/reproduce/scenes/dem/granular_gas_phi0.3.toml --set material.e_pp=0.5)
set_tests_properties(cli.info_scene_bad_override_fails PROPERTIES LABELS unit WILL_FAIL TRUE)
# `cgcm info` refuses what `cgcm run` refuses, with the same message, and reads particle files.
add_test(NAME cli.info_validates_as_run_does
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/info_validation_test.sh $<TARGET_FILE:cgcm> ${CMAKE_CURRENT_BINARY_DIR}/info_validation)
set_tests_properties(cli.info_validates_as_run_does PROPERTIES LABELS unit)
