add_executable(floquet main.cpp exponents_command.cpp factors_command.cpp place_command.cpp
  linearize_command.cpp chart_command.cpp distributed_chart.cpp model_settings.cpp
  lqr_command.cpp lyapunov_command.cpp h2norm_command.cpp riccati_problem.cpp)
target_include_directories(floquet PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(floquet PRIVATE floquet::periodic floquet_cli_common CLI11::CLI11 floquet_warnings)
if(FLOQUET_WITH_MPI)
  target_link_libraries(floquet PRIVATE MPI::MPI_C)
  set_source_files_properties(distributed_chart.cpp PROPERTIES COMPILE_DEFINITIONS FLOQUET_WITH_MPI)
endif()
