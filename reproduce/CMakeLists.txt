# Reproduction tools: `make reproduce` runs reproduce/run.sh, which calls these.
add_subdirectory(ode)
