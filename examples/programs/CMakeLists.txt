# Small programs using the public API exactly as a downstream user would.
# make_synthetic_models regenerates examples/models/synthetic-12-state*.yaml from the synthetic
# test fixtures in tests/support/ (the same definitions the tests and the benchmark use).
add_executable(make_synthetic_models make_synthetic_models.cpp)
target_include_directories(make_synthetic_models PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(make_synthetic_models PRIVATE floquet::periodic floquet_warnings)
target_compile_definitions(make_synthetic_models PRIVATE FLOQUET_VERSION="${PROJECT_VERSION}")

add_executable(stiff_exponents stiff_exponents.cpp)
target_link_libraries(stiff_exponents PRIVATE floquet::periodic floquet_warnings)
