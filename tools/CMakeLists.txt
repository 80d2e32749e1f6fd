add_subdirectory(common)
add_subdirectory(floquet)
add_subdirectory(aqua)
if(FLOQUET_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The matplotlib scripts run by `--plot` (tools/common/plot.cpp). The programs find them relative
# to their own executable (FLOQUET_PLOT_DIR_FROM_BIN, e.g. ../share/floquet/plot), so the build
# tree mirrors the install tree: the scripts are copied to build/share/floquet/plot/ next to
# build/bin/, and `cmake --install` puts them in PREFIX/share/floquet/plot/ next to PREFIX/bin/.
# FLOQUET_PLOT_DIR (the source folder) is what the tests of the scripts themselves run.
set(FLOQUET_PLOT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/plot CACHE INTERNAL "folder of the plot scripts")
file(GLOB FLOQUET_PLOT_SCRIPTS CONFIGURE_DEPENDS ${FLOQUET_PLOT_DIR}/*.py)
set(FLOQUET_PLOT_SCRIPTS ${FLOQUET_PLOT_SCRIPTS} PARENT_SCOPE)
set(FLOQUET_PLOT_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/floquet/plot PARENT_SCOPE)
file(RELATIVE_PATH plot_from_bin /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_DATADIR}/floquet/plot)
cmake_path(ABSOLUTE_PATH plot_from_bin BASE_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
  NORMALIZE OUTPUT_VARIABLE build_plot_dir)
set(copied_scripts "")
foreach(script IN LISTS FLOQUET_PLOT_SCRIPTS)
  cmake_path(GET script FILENAME name)
  add_custom_command(OUTPUT ${build_plot_dir}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${script} ${build_plot_dir}/${name}
    DEPENDS ${script} COMMENT "Copying ${name} to ${build_plot_dir}")
  list(APPEND copied_scripts ${build_plot_dir}/${name})
endforeach()
add_custom_target(floquet_plot_scripts ALL DEPENDS ${copied_scripts})
add_dependencies(floquet_cli_common floquet_plot_scripts)
target_compile_definitions(floquet_cli_common PRIVATE FLOQUET_PLOT_DIR_FROM_BIN="${plot_from_bin}")
