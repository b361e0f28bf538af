# -DCGCM_SANITIZE=address,undefined (any list -fsanitize= accepts): instrument every target
# of this tree, tests included, with UBSan findings fatal so a test that has one fails.
# `make test-sanitize` configures it in its own build directory, build-sanitize, as a Debug
# build (assertions on) at -O1 (ASan's recommended speed/precision trade-off). The
# third-party libraries (VTK, HDF5, Open MPI, GoogleTest) stay uninstrumented.
set(CGCM_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined (empty: none)")
if(CGCM_SANITIZE)
  set(_cgcm_san_flags -fsanitize=${CGCM_SANITIZE} -fno-omit-frame-pointer)
  if(CGCM_SANITIZE MATCHES "undefined")
    # GCC's -fsanitize=undefined leaves out float-cast-overflow (a double outside the range
    # of the integer it is cast to, UB in C++); name it so such casts are caught too.
    list(APPEND _cgcm_san_flags -fsanitize=float-cast-overflow
         -fno-sanitize-recover=undefined,float-cast-overflow)
  endif()
  add_compile_options(-O1 -g ${_cgcm_san_flags})
  add_link_options(${_cgcm_san_flags})
  message(STATUS "cgcm: sanitizers ${CGCM_SANITIZE}: ${_cgcm_san_flags}")
endif()
