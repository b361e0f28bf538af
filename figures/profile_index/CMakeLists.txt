# The index.json of a reproduce profile (reproduce/profiles/README.md), read once for
# `cgcm figures` and `cgcm fit`.
add_library(cgcm_profile_index STATIC profile_index.cpp)
target_include_directories(cgcm_profile_index PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgcm_profile_index PUBLIC cgcm_closures nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
target_compile_features(cgcm_profile_index PUBLIC cxx_std_20)
cgcm_warnings(cgcm_profile_index)
