add_subdirectory(closures)
add_subdirectory(physics)
add_subdirectory(dem)
add_subdirectory(ode)
