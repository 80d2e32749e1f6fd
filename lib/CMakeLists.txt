add_library(floquet_linalg
  src/expm.cpp
  src/logm.cpp
  src/eigen.cpp
  src/periodic_schur.cpp
  src/gauss_legendre.cpp
)
add_library(floquet::linalg ALIAS floquet_linalg)
floquet_precompile_headers(floquet_linalg)
target_include_directories(floquet_linalg PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# POSITION_INDEPENDENT_CODE: the static library also goes into the Python module (a shared object).
set_target_properties(floquet_linalg PROPERTIES EXPORT_NAME linalg POSITION_INDEPENDENT_CODE ON)
target_link_libraries(floquet_linalg
  PUBLIC Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:floquet_warnings> LAPACKE::LAPACKE SLICOT::SLICOT LAPACK::LAPACK)
