add_library(floquet_periodic
  src/errors.cpp
  src/status.cpp
  src/format.cpp
  src/spectrum.cpp
  src/harmonic_fit.cpp
  src/periodic_matrix.cpp
  src/model_file.cpp
  src/matrix_market.cpp
  src/atomic_file.cpp
  src/step_rules.cpp
  src/pim_rule.cpp
  src/npass_rule.cpp
  src/monodromy.cpp
  src/exponents.cpp
  src/floquet_factors.cpp
  src/pole_placement.cpp
  src/linearize.cpp
  src/nonlinear_model_file.cpp
)
add_library(floquet::periodic ALIAS floquet_periodic)
target_include_directories(floquet_periodic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(floquet_periodic
  PUBLIC floquet::linalg Eigen3::Eigen
  PRIVATE floquet_warnings yaml-cpp Threads::Threads Boost::headers muparser::muparser)
