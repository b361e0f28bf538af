# Reproduction tools: `make reproduce` runs reproduce/run.sh, which calls these.
add_executable(cgcm-closure-curves closure_curves.cpp)
target_link_libraries(cgcm-closure-curves PRIVATE cgcm_closures cgcm_physics CLI11::CLI11 fmt::fmt)
cgcm_warnings(cgcm-closure-curves)

add_subdirectory(ode)
add_subdirectory(accuracy)
