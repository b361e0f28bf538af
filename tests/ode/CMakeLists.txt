# tests of the SUNDIALS ODE checks (issue 7)
cgcm_add_gtest(test_ode LABELS physics TIMEOUT 120
  SOURCES test_cooling.cpp test_shear.cpp test_compaction.cpp test_two_fluid.cpp test_hard_cases.cpp test_sundials.cpp
  LIBS cgcm_ode)
