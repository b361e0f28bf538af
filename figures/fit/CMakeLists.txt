# cgcm fit (issue 6, "coefficient fits"): the Table 2 coefficients re-derived from the
# binned tables of cgcm-analyze, weighted least squares with confidence intervals.
# Every fit and the regime rule: README.md here.
# Boost.Math (header-only): the Student t quantile of the confidence intervals.
find_package(Boost 1.74 REQUIRED)
add_library(cgcm_fit STATIC
  students_t.cpp
  nonlinear_least_squares.cpp
  regimes.cpp
  fit_input.cpp
  coefficients.cpp
  fitter.cpp
  fits_non_cohesive.cpp
  fits_cohesive.cpp
  table2_fits.cpp
  report.cpp)
target_include_directories(cgcm_fit PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgcm_fit PUBLIC cgcm_analysis cgcm_profile_index cgcm_closures Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE fmt::fmt Boost::headers)
target_compile_features(cgcm_fit PUBLIC cxx_std_20)
cgcm_warnings(cgcm_fit)
