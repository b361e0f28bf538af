# Analysis of CFD-DEM snapshots (issue 6, "Per-cell fields" and "Binning and extraction"):
# coarse-grained fields on a periodic mapping mesh, binning, extraction of p, mu_b, mu_s,
# J_0, J_u as in section 3 of Gu et al. (2019). Formulas and choices: README.md here.
add_library(cgcm_analysis STATIC
  mapping_mesh.cpp
  cell_fields.cpp
  binning.cpp
  least_squares.cpp
  extraction.cpp
  csv_table.cpp
  analyze.cpp)
target_include_directories(cgcm_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgcm_analysis PUBLIC cgcm_io cgcm_dem Eigen3::Eigen PRIVATE fmt::fmt)
target_compile_features(cgcm_analysis PUBLIC cxx_std_20)
cgcm_warnings(cgcm_analysis)

add_executable(cgcm-analyze cgcm_analyze_main.cpp)
target_link_libraries(cgcm-analyze PRIVATE cgcm_analysis CLI11::CLI11 fmt::fmt)
cgcm_warnings(cgcm-analyze)
set_target_properties(cgcm-analyze PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
