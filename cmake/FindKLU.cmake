# Finds SuiteSparse's KLU sparse LU (Debian: libsuitesparse-dev), which ships no CMake config in
# Debian 12. Defines KLU::KLU with its ordering libraries (AMD, COLAMD, BTF, SuiteSparse_config);
# KLU needs no BLAS.
#
# The static archives are preferred (KLU_PREFER_STATIC, default ON; Debian's are position
# independent): as shared libraries the five would be loaded at every start of the programs,
# 0.4 ms of an 8.3 ms `floquet exponents` run on the development machine (hyperfine, 80 runs),
# for a route most runs never take.
option(KLU_PREFER_STATIC "Link KLU and its ordering libraries from their static archives" ON)
find_path(KLU_INCLUDE_DIR NAMES klu.h PATH_SUFFIXES suitesparse)
foreach(part IN ITEMS klu amd colamd btf suitesparseconfig)
  string(TOUPPER ${part} upper)
  if(upper STREQUAL "KLU")
    set(variable KLU_LIBRARY)
  elseif(upper STREQUAL "SUITESPARSECONFIG")
    set(variable KLU_CONFIG_LIBRARY)
  else()
    set(variable KLU_${upper}_LIBRARY)
  endif()
  if(KLU_PREFER_STATIC)
    find_library(${variable} NAMES lib${part}.a ${part})
  else()
    find_library(${variable} NAMES ${part})
  endif()
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(KLU REQUIRED_VARS KLU_LIBRARY KLU_INCLUDE_DIR KLU_AMD_LIBRARY
  KLU_COLAMD_LIBRARY KLU_BTF_LIBRARY KLU_CONFIG_LIBRARY)
if(KLU_FOUND AND NOT TARGET KLU::KLU)
  add_library(KLU::KLU UNKNOWN IMPORTED)
  set_target_properties(KLU::KLU PROPERTIES
    IMPORTED_LOCATION "${KLU_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${KLU_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES
      "${KLU_AMD_LIBRARY};${KLU_COLAMD_LIBRARY};${KLU_BTF_LIBRARY};${KLU_CONFIG_LIBRARY}")
endif()
mark_as_advanced(KLU_INCLUDE_DIR KLU_LIBRARY KLU_AMD_LIBRARY KLU_COLAMD_LIBRARY KLU_BTF_LIBRARY
  KLU_CONFIG_LIBRARY)
