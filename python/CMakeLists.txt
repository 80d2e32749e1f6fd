# The Python module `floquet` (pybind11): built when pybind11 and the Python development files of
# FLOQUET_PYTHON (Debian's /usr/bin/python3 by default) are found. The build tree's importable
# module is build/python/floquet.cpython-*.so (the tests set PYTHONPATH there); `cmake --install`
# puts it in PREFIX/${FLOQUET_PYTHON_INSTALL_DIR} (lib/python3/dist-packages, Debian's layout).
pybind11_add_module(floquet_python MODULE NO_EXTRAS
  src/module.cpp
  src/arguments.cpp
  src/errors_binding.cpp
  src/periodic_matrix_binding.cpp
  src/exponents_binding.cpp
  src/factors_binding.cpp
  src/placement_binding.cpp
  src/linearize_binding.cpp
  src/lqr_binding.cpp)
set_target_properties(floquet_python PROPERTIES OUTPUT_NAME floquet
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(floquet_python PRIVATE floquet::periodic floquet_warnings)
install(TARGETS floquet_python LIBRARY DESTINATION ${FLOQUET_PYTHON_INSTALL_DIR})
target_compile_definitions(floquet_python PRIVATE FLOQUET_VERSION="${PROJECT_VERSION}")
