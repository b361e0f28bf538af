add_subdirectory(analysis)
add_subdirectory(fit)
