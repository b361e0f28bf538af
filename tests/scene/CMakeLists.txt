cgcm_add_gtest(test_scene LABELS unit SOURCES test_scene_reader.cpp test_initial_particles.cpp LIBS cgcm_scene)
target_compile_definitions(test_scene PRIVATE CGCM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
