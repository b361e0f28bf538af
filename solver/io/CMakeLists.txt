# Output and input (issue 5, Output): VTK XML files for ParaView (.vtp particles, .vti
# cell fields, .pvd indices), HDF5 snapshots and checkpoints (HDF5 C API).
add_library(cgcm_io STATIC
  atomic_file.cpp
  cell_fields.cpp
  checkpoint.cpp
  coordination.cpp
  hdf5_attributes.cpp
  hdf5_handles.cpp
  hdf5_identity.cpp
  pvd_index.cpp
  run_info.cpp
  run_output.cpp
  run_files.cpp
  snapshot.cpp
  vtk_series.cpp
  vtk_writers.cpp)
target_include_directories(cgcm_io PUBLIC ${PROJECT_SOURCE_DIR})
# hdf5::hdf5 (CMake >= 3.19 FindHDF5) is the Open MPI flavour the top-level
# find_package(HDF5) insists on, for the serial writers here and the collective ones of
# solver/parallel alike; its hdf5.h includes mpi.h, hence MPI::MPI_C. VTK's own HDF
# modules (serial HDF5) are not linked.
target_link_libraries(cgcm_io
  PUBLIC cgcm_dem hdf5::hdf5 MPI::MPI_C
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_compile_definitions(cgcm_io PRIVATE CGCM_VERSION="${PROJECT_VERSION}")
target_compile_features(cgcm_io PUBLIC cxx_std_20)
cgcm_warnings(cgcm_io)
# VTK object-factory registration happens in the translation units that use VTK (here),
# so programs linking cgcm_io need no vtk_module_autoinit of their own for these modules.
vtk_module_autoinit(TARGETS cgcm_io MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
