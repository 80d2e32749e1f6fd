add_executable(aqua main.cpp common.cpp simulate_command.cpp trajectory_sidecar.cpp thrust_command.cpp reverse_command.cpp reverse_choice.cpp
  validate_command.cpp
  linearize_command.cpp gains_command.cpp linear_report.cpp vehicle_linear_model.cpp
  control_command.cpp compare_command.cpp control_run.cpp controller_choice.cpp
  uturn_command.cpp)
floquet_precompile_headers(aqua CLI)
target_include_directories(aqua PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aqua PRIVATE floquet::vehicle floquet_lapack_on_demand floquet_cli_common
  CLI11::CLI11 floquet_warnings)
add_dependencies(aqua floquet_lapack)
