# Finds the SLICOT library (Debian: libslicot-dev), which ships no CMake config.
# Defines SLICOT::SLICOT. SLICOT is Fortran 77 with no headers; the project declares the
# routines it calls itself (lib/src/slicot.hpp).
#
# The static archive is preferred (SLICOT_PREFER_STATIC, default ON): Debian's libslicot.so needs
# the generic libblas.so.3 and liblapack.so.3, which with OpenBLAS are two more libraries on top of
# libopenblas.so.0 — three BLAS/LAPACK objects to load and relocate at every start of a program
# (docs/packaging.md, "Start-up"). From the archive, SLICOT's routines call OpenBLAS's LAPACK and
# BLAS directly (the LAPACK::LAPACK of the including project).
option(SLICOT_PREFER_STATIC "Link SLICOT from its static archive when there is one" ON)
if(SLICOT_PREFER_STATIC)
  find_library(SLICOT_LIBRARY NAMES libslicot.a slicot)
else()
  find_library(SLICOT_LIBRARY NAMES slicot)
endif()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SLICOT REQUIRED_VARS SLICOT_LIBRARY)
if(SLICOT_FOUND AND NOT TARGET SLICOT::SLICOT)
  add_library(SLICOT::SLICOT UNKNOWN IMPORTED)
  set_target_properties(SLICOT::SLICOT PROPERTIES IMPORTED_LOCATION "${SLICOT_LIBRARY}")
  target_link_libraries(SLICOT::SLICOT INTERFACE LAPACK::LAPACK BLAS::BLAS)
  if(SLICOT_LIBRARY MATCHES "\\.a$")
    target_link_libraries(SLICOT::SLICOT INTERFACE gfortran)  # the archive's Fortran runtime
  endif()
endif()
mark_as_advanced(SLICOT_LIBRARY)
