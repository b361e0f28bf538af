# cgcm figures: one definition per figure of Gu et al. (2019) (figNN.cpp), the registry,
# the shared helpers and the driver that writes CSV + gnuplot PNG + checks. README.md here.
add_library(cgcm_figures STATIC
  framework.cpp helpers.cpp registry.cpp deviations.cpp
  fig02.cpp fig03.cpp fig04.cpp fig05.cpp fig06.cpp fig07.cpp fig08.cpp fig09.cpp fig10.cpp
  fig11.cpp fig12.cpp fig13.cpp fig14.cpp fig15.cpp fig16.cpp fig17.cpp fig18.cpp fig19.cpp
  fig20.cpp fig21.cpp mesh_pairs.cpp)
target_include_directories(cgcm_figures PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cgcm_figures PUBLIC cgcm_analysis cgcm_profile_index cgcm_closures nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
target_compile_definitions(cgcm_figures PRIVATE CGCM_RENDER_SCRIPT="${PROJECT_SOURCE_DIR}/figures/render_snapshot.py")
cgcm_warnings(cgcm_figures)
