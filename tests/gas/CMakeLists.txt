# Gas phase and two-way coupling tests (issue 4). Default set: label physics.
cgcm_add_gtest(gas_mapping_test LABELS physics SOURCES test_mapping.cpp LIBS cgcm_gas)
cgcm_add_gtest(gas_pressure_solver_test LABELS physics SOURCES test_pressure_solver.cpp LIBS cgcm_gas)
cgcm_add_gtest(gas_taylor_green_test LABELS physics SOURCES test_taylor_green.cpp LIBS cgcm_gas)
cgcm_add_gtest(gas_suspension_test LABELS physics SOURCES test_suspension.cpp LIBS cgcm_gas)
cgcm_add_gtest(gas_settling_test LABELS physics SOURCES test_settling.cpp LIBS cgcm_gas)
cgcm_add_gtest(gas_dem_coupling_test LABELS physics SOURCES test_dem_coupling.cpp LIBS cgcm_gas_dem)
cgcm_add_gtest(gas_coupling_interval_slow LABELS slow SOURCES slow_coupling_interval.cpp LIBS cgcm_gas_dem TIMEOUT 1200)
cgcm_add_gtest(gas_fluidization_slow LABELS slow SOURCES slow_fluidization.cpp LIBS cgcm_gas_dem TIMEOUT 1200)
