# closures: Table 2 of Gu et al. (2019) as a small dependency-free C++20 library.
# To use it in another code: copy this folder, compile lambert_w.cpp and evaluate.cpp,
# and put the folder's parent on the include path (#include "closures/cohesive.hpp").
add_library(cgcm_closures STATIC lambert_w.cpp evaluate.cpp)
target_include_directories(cgcm_closures PUBLIC ${PROJECT_SOURCE_DIR})
cgcm_warnings(cgcm_closures)
