# Building a simulation from a scene (solver/simulation): insertion, random_dense growth
# and relaxation, particle files, overlap reports.
cgcm_add_gtest(test_simulation_build LABELS unit SOURCES test_initial_particles.cpp LIBS cgcm_simulation)
