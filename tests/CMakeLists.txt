include(GoogleTest)

# Shared fixtures: test_support.hpp (folders, bad-model corpus, exponent distances, temporary
# folders), lyapunov.hpp and synthetic_lyapunov_models.hpp (systems with known exponents).
set(FLOQUET_TEST_SUPPORT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/support)

add_executable(test_linalg
  lib/test_expm.cpp
  lib/test_logm.cpp
  lib/test_eigen.cpp
  lib/test_periodic_schur.cpp
  lib/test_gauss_legendre.cpp)
target_link_libraries(test_linalg PRIVATE floquet::linalg GTest::gtest_main floquet_warnings)
gtest_discover_tests(test_linalg DISCOVERY_TIMEOUT 60)

add_executable(test_periodic
  periodic/test_periodic_matrix.cpp
  periodic/test_model_file.cpp
  periodic/test_monodromy.cpp
  periodic/test_exponents.cpp
  periodic/test_step_rules.cpp
  periodic/test_floquet_factors.cpp
  periodic/test_pole_placement.cpp
  periodic/test_linearize.cpp
  periodic/test_nonlinear_model_file.cpp)
target_include_directories(test_periodic PRIVATE ${FLOQUET_TEST_SUPPORT_DIR})
target_link_libraries(test_periodic PRIVATE floquet::periodic GTest::gtest_main floquet_warnings)
target_compile_definitions(test_periodic PRIVATE
  FLOQUET_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/models"
  FLOQUET_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_periodic DISCOVERY_TIMEOUT 60)

add_executable(test_cli tools/test_cli.cpp)
target_include_directories(test_cli PRIVATE ${FLOQUET_TEST_SUPPORT_DIR})
target_link_libraries(test_cli PRIVATE GTest::gtest_main Eigen3::Eigen floquet_warnings)
target_compile_definitions(test_cli PRIVATE
  FLOQUET_CLI="$<TARGET_FILE:floquet>"
  FLOQUET_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/models"
  FLOQUET_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(test_cli floquet)
gtest_discover_tests(test_cli DISCOVERY_TIMEOUT 60)

add_executable(test_vehicle
  vehicle/test_params.cpp
  vehicle/test_body.cpp
  vehicle/test_paddle.cpp
  vehicle/test_reverse.cpp
  vehicle/test_simulator.cpp)
target_link_libraries(test_vehicle PRIVATE floquet::vehicle GTest::gtest_main floquet_warnings)
target_compile_definitions(test_vehicle PRIVATE
  AQUA_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/vehicle")
gtest_discover_tests(test_vehicle DISCOVERY_TIMEOUT 60)

add_executable(test_aqua_cli tools/test_aqua_cli.cpp)
target_include_directories(test_aqua_cli PRIVATE ${FLOQUET_TEST_SUPPORT_DIR})
target_link_libraries(test_aqua_cli PRIVATE GTest::gtest_main Eigen3::Eigen floquet_warnings)
target_compile_definitions(test_aqua_cli PRIVATE
  AQUA_CLI="$<TARGET_FILE:aqua>"
  AQUA_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/vehicle"
  FLOQUET_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/models"
  FLOQUET_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(test_aqua_cli aqua)
gtest_discover_tests(test_aqua_cli DISCOVERY_TIMEOUT 60)
