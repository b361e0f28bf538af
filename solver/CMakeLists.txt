add_subdirectory(physics)
add_subdirectory(dem)
add_subdirectory(app)
add_subdirectory(gas)
