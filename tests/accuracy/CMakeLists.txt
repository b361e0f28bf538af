# Reduced versions of the accuracy-cost sweeps (issue 8): the claimed trends, with
# stated tolerances. Timing is reported by the sweeps, never asserted here.
cgcm_add_gtest(accuracy_timestep_test LABELS physics SOURCES timestep_test.cpp LIBS cgcm_accuracy)
cgcm_add_gtest(accuracy_softening_test LABELS physics SOURCES softening_test.cpp LIBS cgcm_accuracy)
cgcm_add_gtest(accuracy_skin_test LABELS physics SOURCES skin_test.cpp LIBS cgcm_accuracy)
