add_subdirectory(analysis)
add_subdirectory(fit)
add_subdirectory(panels)
