# Internal, header-only: the validating YAML/JSON reader (floquet::detail::YamlReader). Its header
# lives outside the public include directory (internal/include/floquet/internal/) so that only
# targets that link floquet_yaml explicitly — the periodic layer itself and the vehicle layer, both
# PRIVATE — can include it. It needs floquet::periodic's public headers (errors, Matrix Market).
add_library(floquet_yaml INTERFACE)
add_library(floquet::yaml ALIAS floquet_yaml)
target_include_directories(floquet_yaml INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/internal/include)
target_link_libraries(floquet_yaml INTERFACE ${FLOQUET_YAML_CPP} Eigen3::Eigen)

add_library(floquet_periodic
  src/errors.cpp
  src/status.cpp
  src/format.cpp
  src/spectrum.cpp
  src/harmonic_fit.cpp
  src/chart.cpp
  src/periodic_matrix.cpp
  src/model_file.cpp
  src/model_reader.cpp
  src/packed_matrices.cpp
  src/model_expressions.cpp
  src/compiled_expression.cpp
  src/expression_routines.cpp
  src/expressions_linked.cpp
  src/parametric_model.cpp
  src/matrix_market.cpp
  src/input_limits.cpp
  src/atomic_file.cpp
  src/staged_file_registry.cpp
  src/step_rules.cpp
  src/pim_rule.cpp
  src/fixed_size_rules.cpp
  src/npass_rule.cpp
  src/monodromy.cpp
  src/flow_bounds.cpp
  src/exponents.cpp
  src/product_spectrum.cpp
  src/floquet_factors.cpp
  src/gain_table.cpp
  src/pole_placement.cpp
  src/staged_placement.cpp
  src/periodic_riccati.cpp
  src/linearize.cpp
  src/nonlinear_model_file.cpp
  src/periodic_lyapunov.cpp src/periodic_h2_norm.cpp src/stein_equation.cpp
  src/sparse_periodic_matrix.cpp src/sparse_model_file.cpp src/sparse_monodromy.cpp
  src/implicit_sparse_monodromy.cpp src/hill_exponents.cpp
  src/leading_exponents.cpp
)
add_library(floquet::periodic ALIAS floquet_periodic)
floquet_precompile_headers(floquet_periodic)
target_include_directories(floquet_periodic PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# POSITION_INDEPENDENT_CODE: the static library also goes into the Python module (a shared object).
set_target_properties(floquet_periodic PROPERTIES EXPORT_NAME periodic POSITION_INDEPENDENT_CODE ON)
target_link_libraries(floquet_periodic
  PUBLIC floquet::linalg Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:floquet_warnings> $<BUILD_INTERFACE:floquet::yaml> ${FLOQUET_YAML_CPP} Threads::Threads Boost::headers
    muparser::muparser
    $<BUILD_INTERFACE:Spectra::Spectra>)

# GCC 12 reports a -Wuse-after-free false positive inside Eigen's free() as inlined into Spectra's
# UpperHessenbergEigen (Spectra 1.0.1); the location is Eigen's header, which the precompiled
# header includes before any pragma could cover it.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12)
  set_source_files_properties(src/leading_exponents.cpp src/hill_exponents.cpp
    PROPERTIES COMPILE_OPTIONS -Wno-use-after-free)
endif()

# `floquet` links floquet_expressions_on_demand instead of muParser: its expression_api() is the
# table of the plugin floquet_expressions.so, opened on the first expression a model file holds, so
# that the archive's expressions_linked.o — and with it muParser, libgomp and the shared C++
# runtime muParser needs — never enters that program (src/expression_api.hpp). A program that
# links it also needs add_dependencies(PROGRAM floquet_expressions).
floquet_add_plugin(floquet_expressions src/expression_plugin.cpp src/expression_routines.cpp)
target_link_libraries(floquet_expressions PRIVATE floquet_warnings muparser::muparser)

add_library(floquet_expressions_on_demand OBJECT src/expressions_on_demand.cpp)
target_compile_definitions(floquet_expressions_on_demand PRIVATE
  FLOQUET_EXPRESSION_PLUGIN_FROM_BIN="${FLOQUET_PLUGIN_DIR_FROM_BIN}/floquet_expressions.so")
target_link_libraries(floquet_expressions_on_demand PUBLIC ${CMAKE_DL_LIBS}
  PRIVATE floquet_linalg floquet_warnings)
