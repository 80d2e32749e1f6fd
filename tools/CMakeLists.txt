add_subdirectory(common)
add_subdirectory(floquet)
add_subdirectory(aqua)
if(FLOQUET_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The matplotlib scripts run by `--plot` (tools/common/plot.cpp) are used from the source folder.
# An install step will have to install tools/plot/*.py (e.g. to share/floquet/plot/) and point
# FLOQUET_PLOT_DIR there instead.
set(FLOQUET_PLOT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/plot CACHE INTERNAL "folder of the plot scripts")
target_compile_definitions(floquet_cli_common PRIVATE FLOQUET_PLOT_DIR="${FLOQUET_PLOT_DIR}")
