# libFuzzer targets of the parsers (FLOQUET_LIBFUZZER=ON, clang only; top-level CMakeLists adds
# the coverage instrumentation to everything). Each ctest runs FLOQUET_LIBFUZZER_RUNS inputs from
# a fixed seed over the shipped examples and the malformed-input corpus. Label fuzz (and slow).
set(FLOQUET_LIBFUZZER_RUNS 4000 CACHE STRING "inputs per libFuzzer target in ctest")
set(data ${PROJECT_SOURCE_DIR}/tests/data)
set(examples ${PROJECT_SOURCE_DIR}/examples)
set(seeds_model "${examples}/models/*.yaml" "${data}/fuzz_seeds/*.yaml" "${data}/bad_models/*.yaml")
set(seeds_nonlinear "${examples}/nonlinear/*.yaml" "${data}/bad_nonlinear/*.yaml")
set(seeds_matrix_market "${data}/fuzz_seeds/*.mtx" "${data}/bad_models/*.mtx")
set(seeds_vehicle "${examples}/vehicle/*.yaml")
set(seeds_reference "${examples}/references/*.csv")
foreach(parser IN ITEMS model nonlinear matrix_market vehicle reference)
  set(target libfuzz_${parser})
  add_executable(${target} libfuzzer_parsers.cpp)
  target_compile_definitions(${target} PRIVATE FLOQUET_FUZZ_PARSER="${parser}")
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  if(parser STREQUAL "vehicle" OR parser STREQUAL "reference")
    target_compile_definitions(${target} PRIVATE FLOQUET_FUZZ_VEHICLE)
    target_link_libraries(${target} PRIVATE floquet::vehicle floquet_warnings)
  else()
    target_link_libraries(${target} PRIVATE floquet::periodic floquet_warnings)
  endif()
  # A reference is tabulated on a 1 ms grid after parsing: ~50 ms an input under ASan, so a
  # tenth of the runs.
  set(runs ${FLOQUET_LIBFUZZER_RUNS})
  if(parser STREQUAL "reference")
    math(EXPR runs "${runs} / 10")
  endif()
  add_test(NAME LibFuzzer.${parser}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_libfuzzer.py $<TARGET_FILE:${target}>
      --runs ${runs} --seeds ${seeds_${parser}})
  set_tests_properties(LibFuzzer.${parser} PROPERTIES LABELS "fuzz;slow" TIMEOUT 900)
endforeach()
