# Gas-phase tests (issue 4): the pressure solver and the single-phase gas. Default set: label physics.
cgcm_add_gtest(gas_pressure_solver_test LABELS physics SOURCES test_pressure_solver.cpp LIBS cgcm_gas)
cgcm_add_gtest(gas_taylor_green_test LABELS physics SOURCES test_taylor_green.cpp LIBS cgcm_gas)
