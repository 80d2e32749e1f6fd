add_executable(floquet main.cpp exponents_command.cpp leading_exponents_output.cpp factors_command.cpp place_command.cpp
  linearize_command.cpp chart_command.cpp distributed_chart.cpp model_settings.cpp
  lqr_command.cpp lyapunov_command.cpp h2norm_command.cpp riccati_problem.cpp)
floquet_precompile_headers(floquet CLI)
target_include_directories(floquet PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(floquet PRIVATE floquet::periodic floquet_lapack_on_demand floquet_cli_common
  CLI11::CLI11 floquet_warnings)
add_dependencies(floquet floquet_lapack)
target_link_libraries(floquet PRIVATE floquet_expressions_on_demand)
add_dependencies(floquet floquet_expressions)
if(FLOQUET_STATIC_PROGRAM_RUNTIME)  # the static C++ runtime and yaml-cpp (top-level CMakeLists.txt)
  set_target_properties(floquet PROPERTIES FLOQUET_STATIC_RUNTIME ON)
  target_link_options(floquet PRIVATE -static-libstdc++ -static-libgcc)
endif()
# MPI (mpirun -np K floquet chart …) lives in the plugin floquet_mpi.so, loaded by
# distributed_chart.cpp only under mpirun, so that no other run loads Open MPI (mpi_api.hpp). It is
# found relative to the program, as the LAPACK plugin (lib/CMakeLists.txt).
if(FLOQUET_WITH_MPI)
  floquet_add_plugin(floquet_mpi mpi_plugin.cpp)
  target_link_libraries(floquet_mpi PRIVATE MPI::MPI_C floquet_warnings)
  target_link_libraries(floquet PRIVATE ${CMAKE_DL_LIBS})
  add_dependencies(floquet floquet_mpi)
  set_source_files_properties(distributed_chart.cpp PROPERTIES COMPILE_DEFINITIONS
    "FLOQUET_WITH_MPI;FLOQUET_MPI_PLUGIN_FROM_BIN=\"${FLOQUET_PLUGIN_DIR_FROM_BIN}/floquet_mpi.so\"")
endif()
