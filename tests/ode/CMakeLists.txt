# tests of the SUNDIALS ODE checks (issue 7)
cgcm_add_gtest(test_ode LABELS physics TIMEOUT 120
  SOURCES test_cooling.cpp test_shear.cpp test_compaction.cpp test_two_fluid.cpp test_hard_cases.cpp test_sundials.cpp
  LIBS cgcm_ode)
# issue 7 item 5: the cooling ODE against a DEM granular gas (default: < 40 s on one core)
cgcm_add_gtest(test_ode_dem LABELS physics TIMEOUT 300 SOURCES test_dem_cross_check.cpp LIBS cgcm_ode cgcm_simulation cgcm_accuracy)
cgcm_add_gtest(test_ode_dem_slow LABELS slow TIMEOUT 1800 SOURCES test_dem_cross_check_slow.cpp LIBS cgcm_ode cgcm_simulation cgcm_accuracy)
