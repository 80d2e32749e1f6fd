add_library(floquet_linalg
  src/expm.cpp
  src/logm.cpp
  src/eigen.cpp
  src/periodic_schur.cpp
  src/gauss_legendre.cpp
)
add_library(floquet::linalg ALIAS floquet_linalg)
target_include_directories(floquet_linalg PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(floquet_linalg
  PUBLIC Eigen3::Eigen
  PRIVATE floquet_warnings LAPACKE::LAPACKE SLICOT::SLICOT LAPACK::LAPACK)
