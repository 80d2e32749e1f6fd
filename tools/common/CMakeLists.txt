# Pieces shared by the command-line front ends.
add_library(floquet_cli_common STATIC json_writer.cpp json_values.cpp run_commands.cpp progress_bar.cpp
  plot.cpp gain_table_files.cpp placement_arguments.cpp
  output_files.cpp interrupt_cleanup.cpp cli_conventions.cpp
  unconverged.cpp process_heap.cpp)
floquet_precompile_headers(floquet_cli_common CLI)
target_include_directories(floquet_cli_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(floquet_cli_common PUBLIC CLI11::CLI11 floquet::periodic PRIVATE floquet_warnings)
target_compile_definitions(floquet_cli_common PRIVATE FLOQUET_VERSION="${PROJECT_VERSION}")
