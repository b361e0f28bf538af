# Pair-interaction physics shared by the DEM, the gas coupling and `cgcm info`.
add_library(cgcm_physics INTERFACE)
target_include_directories(cgcm_physics INTERFACE ${PROJECT_SOURCE_DIR})
