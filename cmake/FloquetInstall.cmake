# `cmake --install build --prefix P`: the three libraries and their public headers, the programs
# floquet and aqua, the plot scripts they run (P/share/floquet/plot/, found relative to the
# installed program), and the CMake package (P/lib/cmake/floquet/: floquetConfig.cmake, its version
# file, the exported targets floquet::linalg, floquet::periodic, floquet::vehicle, and the two find
# modules of the dependencies that ship no CMake config). Tests, benchmarks, examples and the
# internal YAML reader (periodic/internal/) are not installed.
include(CMakePackageConfigHelpers)

set(FLOQUET_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/floquet)

install(TARGETS floquet_linalg floquet_periodic floquet_vehicle EXPORT floquetTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY lib/include/ periodic/include/ vehicle/include/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(TARGETS floquet aqua RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${FLOQUET_PLOT_SCRIPTS} DESTINATION ${FLOQUET_PLOT_INSTALL_DIR})

install(EXPORT floquetTargets NAMESPACE floquet:: DESTINATION ${FLOQUET_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/floquetConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/floquetConfig.cmake INSTALL_DESTINATION ${FLOQUET_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/floquetConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/floquetConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/floquetConfigVersion.cmake
  cmake/FindLAPACKE.cmake cmake/FindSLICOT.cmake cmake/FindKLU.cmake
  DESTINATION ${FLOQUET_INSTALL_CMAKEDIR})
