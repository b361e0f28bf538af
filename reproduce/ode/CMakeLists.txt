# SUNDIALS ODE checks (issue 7): library cgcm_ode and the executable cgcm-ode-checks.
add_library(cgcm_ode STATIC
  sundials.cpp integrate.cpp homogeneous_cooling.cpp homogeneous_shear.cpp compaction_dilation.cpp two_fluid_0d.cpp)
target_include_directories(cgcm_ode PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgcm_ode PUBLIC cgcm_closures cgcm_physics SUNDIALS::cvode SUNDIALS::kinsol SUNDIALS::arkode)
cgcm_warnings(cgcm_ode)

# main.cpp: the command line; checks_*.cpp: its sections; check_output: CSV, gnuplot, timing
add_executable(cgcm-ode-checks
  main.cpp check_output.cpp checks_cooling_shear.cpp checks_compaction_two_fluid.cpp checks_cost.cpp)
target_link_libraries(cgcm-ode-checks PRIVATE cgcm_ode CLI11::CLI11 fmt::fmt)
cgcm_warnings(cgcm-ode-checks)
