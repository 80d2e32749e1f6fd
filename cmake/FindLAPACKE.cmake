# Finds LAPACKE, the C interface to LAPACK (Debian: liblapacke-dev), which ships no CMake config.
# Defines LAPACKE::LAPACKE.
#
# The static archive is preferred (LAPACKE_PREFER_STATIC, default ON) for the reason given in
# FindSLICOT.cmake: Debian's liblapacke.so needs the generic libblas.so.3, liblapack.so.3 and
# libtmglib.so.3; from the archive the wrappers call OpenBLAS's LAPACK (LAPACK::LAPACK) directly.
option(LAPACKE_PREFER_STATIC "Link LAPACKE from its static archive when there is one" ON)
find_path(LAPACKE_INCLUDE_DIR NAMES lapacke.h)
if(LAPACKE_PREFER_STATIC)
  find_library(LAPACKE_LIBRARY NAMES liblapacke.a lapacke)
else()
  find_library(LAPACKE_LIBRARY NAMES lapacke)
endif()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(LAPACKE REQUIRED_VARS LAPACKE_LIBRARY LAPACKE_INCLUDE_DIR)
if(LAPACKE_FOUND AND NOT TARGET LAPACKE::LAPACKE)
  add_library(LAPACKE::LAPACKE UNKNOWN IMPORTED)
  set_target_properties(LAPACKE::LAPACKE PROPERTIES
    IMPORTED_LOCATION "${LAPACKE_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${LAPACKE_INCLUDE_DIR}")
  target_link_libraries(LAPACKE::LAPACKE INTERFACE LAPACK::LAPACK)
endif()
mark_as_advanced(LAPACKE_INCLUDE_DIR LAPACKE_LIBRARY)
