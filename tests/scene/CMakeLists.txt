cgcm_add_gtest(test_scene LABELS unit SOURCES test_scene_reader.cpp LIBS cgcm_scene)
target_compile_definitions(test_scene PRIVATE CGCM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Mutation fuzzer of the scene reader through `cgcm info` (seeded, deterministic): every
# mutant of the shipped scenes is accepted (exit 0, the report) or rejected (exit 2, a
# message naming the file); never a crash, a sanitizer report or a hang. Failing mutants
# are kept in fuzz_failures/ (rerun one with --only N).
# A sanitized `cgcm info` is slower (~0.1 s, normal build ~15 ms): a longer per-mutant limit.
if(CGCM_SANITIZE)
  set(_fuzz_timeout 30)
else()
  set(_fuzz_timeout 10)
endif()
add_test(NAME scene.reader_fuzz
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_scene_reader.py
                 --cgcm $<TARGET_FILE:cgcm> --source-dir ${PROJECT_SOURCE_DIR}
                 --seed 20190601 --count 2000 --jobs 2 --timeout ${_fuzz_timeout}
                 --keep ${CMAKE_CURRENT_BINARY_DIR}/fuzz_failures)
set_tests_properties(scene.reader_fuzz PROPERTIES LABELS unit TIMEOUT 900)
