# Precompiled headers for the targets with many translation units.
#
# Nearly every source includes <Eigen/Dense> (through the public headers), every test source
# includes GoogleTest and every command source CLI11. Parsing them costs, per translation unit on
# the 2-core development machine: <Eigen/Dense> 1.7 s, <gtest/gtest.h> 1.2–1.6 s, <CLI/CLI.hpp>
# 3.6–4.0 s (g++ -O2 and clang++ -O1 with ASan alike) — a third of the CPU time of a whole build,
# paid again by each of the three builds of scripts/check.sh. A target's precompiled header is
# parsed once and loaded by each of its sources.
#
# Sources must still include what they use: the header is only an accelerator. The consumer build
# of scripts/check_install.sh compiles against the installed headers without it, and
# -DFLOQUET_PRECOMPILE_HEADERS=OFF builds everything without it.
option(FLOQUET_PRECOMPILE_HEADERS "Precompile the heavy third-party headers of the larger targets" ON)

# Not <complex>: included before Eigen, it changes the code GCC 12 generates for Eigen's complex
# matrix-vector kernels (lib/src/eigen.cpp), and with it the last bits of some multipliers; without
# it a build with the precompiled headers computes exactly what a build without them computes.
set(FLOQUET_PCH_CORE <algorithm> <cmath> <filesystem> <functional> <memory> <optional> <sstream>
  <string> <vector> <Eigen/Dense>)

# floquet_precompile_headers(TARGET [TESTS] [CLI]): the core set, plus GoogleTest (TESTS) or CLI11
# (CLI).
function(floquet_precompile_headers target)
  if(NOT FLOQUET_PRECOMPILE_HEADERS)
    return()
  endif()
  cmake_parse_arguments(PARSE_ARGV 1 PCH "TESTS;CLI" "" "")
  set(headers ${FLOQUET_PCH_CORE})
  if(PCH_TESTS)
    list(APPEND headers <gtest/gtest.h>)
  endif()
  if(PCH_CLI)
    list(APPEND headers <CLI/CLI.hpp>)
  endif()
  target_precompile_headers(${target} PRIVATE ${headers})
endfunction()
