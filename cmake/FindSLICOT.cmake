# Finds the SLICOT library (Debian: libslicot-dev), which ships no CMake config.
# Defines SLICOT::SLICOT. SLICOT is Fortran 77 with no headers; the project declares the
# routines it calls itself (lib/src/slicot.hpp).
find_library(SLICOT_LIBRARY NAMES slicot)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SLICOT REQUIRED_VARS SLICOT_LIBRARY)
if(SLICOT_FOUND AND NOT TARGET SLICOT::SLICOT)
  add_library(SLICOT::SLICOT UNKNOWN IMPORTED)
  set_target_properties(SLICOT::SLICOT PROPERTIES IMPORTED_LOCATION "${SLICOT_LIBRARY}")
  target_link_libraries(SLICOT::SLICOT INTERFACE LAPACK::LAPACK BLAS::BLAS)
endif()
mark_as_advanced(SLICOT_LIBRARY)
