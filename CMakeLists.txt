cmake_minimum_required(VERSION 3.22)
project(floquet VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(FloquetPrecompiledHeaders)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLOQUET_BUILD_TESTS "Build the test suite" ON)
option(FLOQUET_BUILD_BENCHMARKS "Build the benchmarks under tools/bench" ON)
option(FLOQUET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FLOQUET_WERROR "Treat warnings as errors" OFF)
option(FLOQUET_BUILD_PYTHON "Build the Python module floquet when pybind11 is found" ON)
set(FLOQUET_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
  "where `cmake --install` puts the Python module, relative to the prefix")

# All executables in one place so the README commands and tests can name them.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

add_library(floquet_warnings INTERFACE)
target_compile_options(floquet_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(FLOQUET_WERROR)
  target_compile_options(floquet_warnings INTERFACE -Werror)
endif()
option(FLOQUET_SANITIZE_THREAD "Build with ThreadSanitizer (the threaded tests: ctest -L tsan)" OFF)
if(FLOQUET_SANITIZE AND FLOQUET_SANITIZE_THREAD)
  message(FATAL_ERROR "FLOQUET_SANITIZE and FLOQUET_SANITIZE_THREAD exclude each other")
endif()
# UBSan without its object-size and pointer-overflow checks: AddressSanitizer already traps every
# access outside an object, and these two checks alone made an Eigen-heavy source take a quarter
# longer to compile (lib/src/logm.cpp, clang 14 -O1 as scripts/check.sh builds it: 31.9 s with
# them, 25.4 s without).
if(FLOQUET_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=object-size,pointer-overflow
    -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets of the parsers (tests/fuzz/): clang only; every target gets the coverage
# instrumentation libFuzzer needs. Usually together with FLOQUET_SANITIZE=ON.
option(FLOQUET_LIBFUZZER "Build the libFuzzer targets of the parsers (clang)" OFF)
if(FLOQUET_LIBFUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FLOQUET_LIBFUZZER needs clang (CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(FLOQUET_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# Only the shared libraries a program calls become its dependencies (a static library's private
# dependency that the program's objects never reach is not loaded at start).
add_link_options(LINKER:--as-needed)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
set(BLA_VENDOR OpenBLAS)
find_package(BLAS REQUIRED)
find_package(LAPACK REQUIRED)
find_package(LAPACKE REQUIRED)
find_package(SLICOT REQUIRED)
find_package(KLU REQUIRED)
find_package(yaml-cpp REQUIRED)
# `floquet` runs on the static C++ runtime and yaml-cpp's static archive (docs/packaging.md,
# "Start-up"): loading and binding the shared libstdc++, libgcc_s and yaml-cpp was about 1.5 ms of
# each run. Only that program: `aqua` needs pagmo2, a shared C++ library; the libraries, the tests
# and the Python module keep the shared runtime. Off under the sanitizers, whose runtimes expect it.
option(FLOQUET_STATIC_PROGRAM_RUNTIME "Link floquet with the static C++ runtime and yaml-cpp" ON)
if(FLOQUET_SANITIZE OR FLOQUET_SANITIZE_THREAD OR FLOQUET_LIBFUZZER)
  set(FLOQUET_STATIC_PROGRAM_RUNTIME OFF)
endif()
# The archive beside the shared library the yaml-cpp package found, so that both are one version:
# YAML_CPP_LIBRARY_DIR where the package sets it (0.8), else the imported target's file (0.7:
# `yaml-cpp`; 0.8: `yaml-cpp::yaml-cpp`). A plain variable, not a cached search, so that a build
# tree follows the yaml-cpp it is configured with.
if(DEFINED YAML_CPP_LIBRARY_DIR AND YAML_CPP_LIBRARY_DIR)
  set(yaml_cpp_dir "${YAML_CPP_LIBRARY_DIR}")
else()
  if(TARGET yaml-cpp::yaml-cpp)
    get_target_property(yaml_cpp_shared yaml-cpp::yaml-cpp LOCATION)
  else()
    get_target_property(yaml_cpp_shared yaml-cpp LOCATION)
  endif()
  get_filename_component(yaml_cpp_dir "${yaml_cpp_shared}" DIRECTORY)
endif()
set(YAML_CPP_STATIC_LIBRARY "")
if(yaml_cpp_dir AND EXISTS "${yaml_cpp_dir}/libyaml-cpp.a")
  set(YAML_CPP_STATIC_LIBRARY "${yaml_cpp_dir}/libyaml-cpp.a")
endif()
include(CheckLinkerFlag)
check_linker_flag(CXX "-static-libstdc++;-static-libgcc" FLOQUET_HAS_STATIC_LIBSTDCXX)
if(FLOQUET_STATIC_PROGRAM_RUNTIME AND NOT (YAML_CPP_STATIC_LIBRARY AND FLOQUET_HAS_STATIC_LIBSTDCXX))
  message(STATUS "floquet: no libyaml-cpp.a in '${yaml_cpp_dir}' or no static libstdc++; "
    "floquet keeps the shared C++ runtime")
  set(FLOQUET_STATIC_PROGRAM_RUNTIME OFF)
endif()
# yaml-cpp as the libraries link it: the static archive for a program whose FLOQUET_STATIC_RUNTIME
# property is on (the property of the program being linked, not of the library), else the shared
# library. The archive is not position-independent, so it can only go into programs.
if(FLOQUET_STATIC_PROGRAM_RUNTIME)
  set(FLOQUET_YAML_CPP
    "$<BUILD_INTERFACE:$<IF:$<BOOL:$<TARGET_PROPERTY:FLOQUET_STATIC_RUNTIME>>,${YAML_CPP_STATIC_LIBRARY},yaml-cpp>>"
    "$<INSTALL_INTERFACE:yaml-cpp>")
else()
  set(FLOQUET_YAML_CPP yaml-cpp)
endif()
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(muparser REQUIRED)
# The U-turn optimization (vehicle/): pagmo2's population methods and NLopt's COBYLA.
find_package(Pagmo REQUIRED)
find_package(NLopt REQUIRED)
if(TARGET NLopt::nlopt_cxx)
  set(FLOQUET_NLOPT_TARGET NLopt::nlopt_cxx)
else()
  set(FLOQUET_NLOPT_TARGET NLopt::nlopt)
endif()
# Krylov eigensolvers (header-only) for the leading multipliers of large sparse models.
find_package(Spectra 1.0 REQUIRED CONFIG PATHS /usr/share/spectra/cmake)
# Distributed stability charts (mpirun -np K floquet chart …) when OpenMPI is installed.
find_package(MPI COMPONENTS C QUIET)
option(FLOQUET_WITH_MPI "Build MPI support into 'floquet chart'" ${MPI_C_FOUND})

# Plugins (the LAPACK routines of the command-line programs, MPI) are found relative to the
# program: build/lib/floquet/ beside build/bin/, PREFIX/lib/floquet/ when installed.
file(RELATIVE_PATH FLOQUET_PLUGIN_DIR_FROM_BIN /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR}/floquet)
cmake_path(ABSOLUTE_PATH FLOQUET_PLUGIN_DIR_FROM_BIN BASE_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
  NORMALIZE OUTPUT_VARIABLE FLOQUET_BUILD_PLUGIN_DIR)

# A plugin of the programs (LAPACK, muParser, MPI): a MODULE named NAME.so, without the lib prefix,
# in build/lib/floquet/ and PREFIX/lib/floquet/ where the programs look for it
# (floquet/linalg/plugin_symbol.hpp), exporting only the symbols it marks visible.
function(floquet_add_plugin name)
  add_library(${name} MODULE ${ARGN})
  set_target_properties(${name} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY
    ${FLOQUET_BUILD_PLUGIN_DIR} CXX_VISIBILITY_PRESET hidden)
  install(TARGETS ${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/floquet)
endfunction()

add_subdirectory(lib)
add_subdirectory(periodic)
add_subdirectory(vehicle)
add_subdirectory(tools)
add_subdirectory(examples/programs)

# The Python module, with Debian's /usr/bin/python3 unless Python_EXECUTABLE says otherwise (a
# python3 earlier on PATH, e.g. pyenv's, would lack python3-numpy). Not in a sanitizer build: an
# ASan module cannot be imported into an interpreter that was not started with the ASan runtime.
if(FLOQUET_BUILD_PYTHON AND NOT FLOQUET_SANITIZE)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "floquet: pybind11 or the Python development files not found; no Python module")
  endif()
endif()
include(FloquetInstall)

if(FLOQUET_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
