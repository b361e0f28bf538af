# The `cgcm` command line: one file per subcommand, a library so tests can call them.
add_library(cgcm_app STATIC closures_command.cpp info_command.cpp scene_info.cpp decomposition_info.cpp cost_model.cpp run_command.cpp run_driver.cpp distributed_run.cpp run_steps.cpp run_summary.cpp fit_command.cpp)
target_link_libraries(cgcm_app PUBLIC cgcm_closures cgcm_physics cgcm_scene cgcm_simulation cgcm_io cgcm_parallel cgcm_parallel_simulation cgcm_parallel_io CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
target_include_directories(cgcm_app PUBLIC ${PROJECT_SOURCE_DIR})
# cgcm fit: the Table 2 coefficient fits (figures/fit).
target_link_libraries(cgcm_app PUBLIC cgcm_fit)
# cgcm figures: figures 2-21 from a profile's analysis tables (figures/panels).
target_sources(cgcm_app PRIVATE figures_command.cpp)
target_link_libraries(cgcm_app PUBLIC cgcm_figures)
cgcm_warnings(cgcm_app)

add_executable(cgcm main.cpp)
target_link_libraries(cgcm PRIVATE cgcm_app)
cgcm_warnings(cgcm)
# The executable sits at the top of the build tree: build/cgcm
set_target_properties(cgcm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
