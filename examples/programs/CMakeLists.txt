# Small programs using the public API exactly as a downstream user would.
# make_synthetic_models regenerates examples/models/synthetic-12-state*.yaml from the synthetic
# test fixtures in tests/support/ (the same definitions the tests and the benchmark use).
add_executable(make_synthetic_models make_synthetic_models.cpp)
target_include_directories(make_synthetic_models PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(make_synthetic_models PRIVATE floquet::periodic floquet_warnings)
target_compile_definitions(make_synthetic_models PRIVATE FLOQUET_VERSION="${PROJECT_VERSION}")

add_executable(stiff_exponents stiff_exponents.cpp)
target_link_libraries(stiff_exponents PRIVATE floquet::periodic floquet_warnings)

# make_sparse_model writes the large sparse models with known exponents of the sparse route's
# benchmark (tools/bench/bench_sparse_exponents.py) and command-line tests.
add_executable(make_sparse_model make_sparse_model.cpp)
target_include_directories(make_sparse_model PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(make_sparse_model PRIVATE floquet::periodic floquet_warnings)
target_compile_definitions(make_sparse_model PRIVATE FLOQUET_VERSION="${PROJECT_VERSION}")
