# Two-way gas-particle coupling tests (solver/coupling): mapping and interpolation, the
# coupled gas step with prescribed particles, and the CFD-DEM step with the DEM.
cgcm_add_gtest(coupling_mapping_test LABELS physics SOURCES test_mapping.cpp LIBS cgcm_coupling)
cgcm_add_gtest(coupling_suspension_test LABELS physics SOURCES test_suspension.cpp LIBS cgcm_coupling)
cgcm_add_gtest(coupling_settling_test LABELS physics SOURCES test_settling.cpp LIBS cgcm_coupling)
cgcm_add_gtest(coupling_cfd_dem_step_test LABELS physics SOURCES test_cfd_dem_step.cpp LIBS cgcm_coupling)
cgcm_add_gtest(coupling_interval_slow LABELS slow SOURCES slow_coupling_interval.cpp LIBS cgcm_coupling TIMEOUT 1200)
cgcm_add_gtest(coupling_fluidization_slow LABELS slow SOURCES slow_fluidization.cpp LIBS cgcm_coupling TIMEOUT 1200)
