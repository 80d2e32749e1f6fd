#!/usr/bin/env bash
# README command 2 (and CI): install what is missing, build, run the whole test suite; then the
# reliability harness (docs/reliability.md): the clang-format check, the AddressSanitizer +
# UndefinedBehaviorSanitizer build (unit tests, mutation fuzzers, libFuzzer targets) and the
# ThreadSanitizer build (the threaded tests). The sanitizer builds are Debug -O1 in their own
# folders and build only the targets they run. FLOQUET_CHECK_QUICK=1 stops after the Release
# test suite; FLOQUET_CHECK_TSAN=0 skips the ThreadSanitizer stage.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
stage() { echo "check: $1 ($(date -u +%H:%M:%S))"; }

stage "Release build and the whole test suite"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2 --timeout 600
bash scripts/check_install.sh build
if [ "${FLOQUET_CHECK_QUICK:-0}" = 1 ]; then exit 0; fi

stage "clang-format"
bash scripts/check_format.sh

sanitizer_flags=(-G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_FLAGS_DEBUG="-g1 -O1"
  -DCMAKE_CXX_FLAGS_DEBUG="-g1 -O1" -DFLOQUET_BUILD_BENCHMARKS=OFF -DFLOQUET_WITH_MPI=OFF)
asan_targets=(test_linalg test_periodic test_vehicle floquet aqua)
# clang builds the ASan+UBSan configuration when present, with the libFuzzer targets.
if command -v clang++ >/dev/null; then
  export CC=clang CXX=clang++
  sanitizer_flags+=(-DFLOQUET_LIBFUZZER=ON)
  asan_targets+=(libfuzz_model libfuzz_nonlinear libfuzz_matrix_market libfuzz_vehicle
    libfuzz_reference)
fi

stage "ASan+UBSan build"
cmake -S . -B build-asan "${sanitizer_flags[@]}" -DFLOQUET_SANITIZE=ON -DFLOQUET_FUZZ_CASES=200
cmake --build build-asan -j2 --target "${asan_targets[@]}"
stage "ASan+UBSan: unit tests, fuzzers"
export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The slow unit tests (more than ~0.4 s in Release) are left to the Release run: under ASan at
# -O1 they would take most of the budget.
ctest --test-dir build-asan --output-on-failure -j2 --timeout 1200 -L unit -LE slow
ctest --test-dir build-asan --output-on-failure -j2 --timeout 1200 -L fuzz

if [ "${FLOQUET_CHECK_TSAN:-1}" = 0 ]; then
  stage "done (ThreadSanitizer skipped)"
  exit 0
fi
stage "ThreadSanitizer build"
cmake -S . -B build-tsan "${sanitizer_flags[@]}" -DFLOQUET_LIBFUZZER=OFF -DFLOQUET_SANITIZE_THREAD=ON
cmake --build build-tsan -j2 --target test_threads
stage "ThreadSanitizer: the threaded tests"
OPENBLAS_NUM_THREADS=1 ctest --test-dir build-tsan --output-on-failure -j2 --timeout 900 -L tsan
stage "done"
