add_subdirectory(analysis)
add_subdirectory(profile_index)
add_subdirectory(fit)
add_subdirectory(panels)
