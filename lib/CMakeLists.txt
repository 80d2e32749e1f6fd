add_library(floquet_linalg
  src/expm.cpp
  src/logm.cpp
  src/eigen.cpp
  src/periodic_schur.cpp
  src/gauss_legendre.cpp
  src/lapack_routines.cpp
  src/lapack_linked.cpp
  src/product.cpp
  src/expmv.cpp
  src/sparse_lu.cpp
  src/plugin_symbol.cpp
)
add_library(floquet::linalg ALIAS floquet_linalg)
floquet_precompile_headers(floquet_linalg)
target_include_directories(floquet_linalg PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# POSITION_INDEPENDENT_CODE: the static library also goes into the Python module (a shared object).
set_target_properties(floquet_linalg PROPERTIES EXPORT_NAME linalg POSITION_INDEPENDENT_CODE ON)
target_link_libraries(floquet_linalg
  PUBLIC Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:floquet_warnings> LAPACKE::LAPACKE SLICOT::SLICOT LAPACK::LAPACK
    KLU::KLU Threads::Threads ${CMAKE_DL_LIBS})

# The command-line programs link floquet_lapack_on_demand instead of LAPACK: its object defines
# lapack_api() as the table of the plugin floquet_lapack.so, opened on first use, so that the
# archive's lapack_linked.o — and with it LAPACKE, SLICOT and OpenBLAS — never enters the program
# (src/lapack_api.hpp). A program that never calls a LAPACK routine then never loads OpenBLAS,
# whose loading and relocation were a third of a small model's whole run (docs/packaging.md).
floquet_add_plugin(floquet_lapack src/lapack_plugin.cpp src/lapack_routines.cpp)
# --exclude-libs: the plugin exports its table, not the LAPACKE and SLICOT routines inside it.
target_link_options(floquet_lapack PRIVATE LINKER:--exclude-libs,ALL)
# OpenBLAS goes into the plugin from its static archive (Debian: libopenblas-pthread-dev) when there
# is one. Loaded as libopenblas.so.0, its kernel tables for every CPU type cost ~14000 symbol
# lookups at every load (0.7 ms of a 2.6 ms `floquet exponents` run, docs/packaging.md); linked in
# with --exclude-libs they are relative relocations, resolved without a lookup. The plugin is then
# ~26 MB, of which a run maps only the kernels of its CPU.
option(FLOQUET_PLUGIN_STATIC_OPENBLAS "Link OpenBLAS into floquet_lapack.so from libopenblas.a" ON)
if(FLOQUET_PLUGIN_STATIC_OPENBLAS)
  find_library(OPENBLAS_STATIC_LIBRARY NAMES libopenblas.a
    PATH_SUFFIXES openblas-pthread openblas-openmp openblas-serial)
  mark_as_advanced(OPENBLAS_STATIC_LIBRARY)
endif()
if(FLOQUET_PLUGIN_STATIC_OPENBLAS AND OPENBLAS_STATIC_LIBRARY)
  # The archives by path, in this order, so that nothing resolves to the shared libopenblas.so
  # that the LAPACKE:: and SLICOT:: targets would bring.
  target_include_directories(floquet_lapack PRIVATE ${LAPACKE_INCLUDE_DIR})
  target_link_libraries(floquet_lapack PRIVATE floquet_warnings ${LAPACKE_LIBRARY} ${SLICOT_LIBRARY}
    ${OPENBLAS_STATIC_LIBRARY} gfortran Threads::Threads)
else()
  target_link_libraries(floquet_lapack PRIVATE floquet_warnings LAPACKE::LAPACKE SLICOT::SLICOT
    LAPACK::LAPACK)
endif()
# With `floquet` on the static C++ runtime, a plugin that needed the shared one would load it at
# its first use; the plugin calls nothing across its C table, so it carries its own copy.
if(FLOQUET_STATIC_PROGRAM_RUNTIME)
  target_link_options(floquet_lapack PRIVATE -static-libstdc++ -static-libgcc)
endif()

# A program that links it also needs add_dependencies(PROGRAM floquet_lapack): the plugin is
# loaded at run time, so nothing in the link says it must be built first.
add_library(floquet_lapack_on_demand OBJECT src/lapack_on_demand.cpp)
target_compile_definitions(floquet_lapack_on_demand PRIVATE
  FLOQUET_LAPACK_PLUGIN_FROM_BIN="${FLOQUET_PLUGIN_DIR_FROM_BIN}/floquet_lapack.so")
target_link_libraries(floquet_lapack_on_demand PUBLIC ${CMAKE_DL_LIBS}
  PRIVATE floquet_linalg floquet_warnings)
