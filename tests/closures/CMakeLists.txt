cgcm_add_gtest(test_closures LABELS unit
  SOURCES test_lambert_w.cpp test_table2_values.cpp test_limits.cpp test_hard_cases.cpp
  LIBS cgcm_closures)
