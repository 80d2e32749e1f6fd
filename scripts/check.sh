#!/usr/bin/env bash
# README command 2 (and CI): install what is missing, build, run the whole test suite; then the
# reliability harness (docs/reliability.md): the clang-format check, the AddressSanitizer +
# UndefinedBehaviorSanitizer build (unit tests, fuzzers), the ThreadSanitizer build (the threaded
# tests). The sanitizer builds are Debug -O1 in their own folders and build only what they run.
# FLOQUET_CHECK_QUICK=1 stops after the Release test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
stage() { echo "check: $1 ($(date -u +%H:%M:%S))"; }

stage "Release build and the whole test suite"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2 --timeout 600
[ "${FLOQUET_CHECK_QUICK:-0}" = 1 ] && exit 0

stage "clang-format"
bash scripts/check_format.sh

# Sanitizer builds: Debug at -O1 (fast to build, not too slow to run), no benchmarks.
sanitizer_flags=(-G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_FLAGS_DEBUG="-g -O1"
  -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" -DFLOQUET_BUILD_BENCHMARKS=OFF -DFLOQUET_WITH_MPI=OFF)

stage "ASan+UBSan build"
cmake -S . -B build-asan "${sanitizer_flags[@]}" -DFLOQUET_SANITIZE=ON -DFLOQUET_FUZZ_CASES=600
cmake --build build-asan -j2 --target test_linalg test_periodic test_vehicle floquet aqua
stage "ASan+UBSan: unit tests and fuzzers"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-asan --output-on-failure -j2 --timeout 1200 -L 'unit|fuzz' -LE slow
ctest --test-dir build-asan --output-on-failure -j2 --timeout 1200 -L fuzz

stage "ThreadSanitizer build"
cmake -S . -B build-tsan "${sanitizer_flags[@]}" -DFLOQUET_SANITIZE_THREAD=ON
cmake --build build-tsan -j2 --target test_periodic test_vehicle
stage "ThreadSanitizer: the threaded tests"
OPENBLAS_NUM_THREADS=1 ctest --test-dir build-tsan --output-on-failure -j2 --timeout 900 -L tsan
stage "done"
