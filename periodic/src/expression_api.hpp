// The muParser calls of the model readers, as a table of plain C functions, so that a program can
// leave muParser out of its start-up (docs/packaging.md, "Start-up"): muParser is a shared C++
// library, and with it come the shared libstdc++ and libgomp, whose loading and symbol lookups
// were about 1.6 ms of every `floquet` run, also of the many that read no expression.
//
// Two definitions of expression_api() exist and a program links exactly one (as lapack_api.hpp):
//  - expressions_linked.cpp, in the floquet_periodic archive: muParser linked into the program
//    (the tests, the Python module, `aqua` and every program of the installed library);
//  - expressions_on_demand.cpp, the object library floquet_expressions_on_demand that `floquet`
//    links: the table of the plugin floquet_expressions.so, opened on the first expression.
//
// No C++ object or exception crosses the table: the plugin may run on another copy of the C++
// runtime than the program (`floquet` links libstdc++ statically).
#pragma once

namespace floquet::detail {

// Why a call failed: muParser's message, and what kind of failure (an unknown name: then `token`
// is it; out of memory; anything else). Filled only by a call that fails (so not zeroed for each
// of the many that do not).
enum ExpressionFailureKind : int {
  failure_in_expression = 0,
  failure_unknown_name = 1,
  failure_out_of_memory = 2
};
struct ExpressionFailure {
  int kind;  // an ExpressionFailureKind
  char token[128];
  char message[512];
};

// None of these throws: expression_routines.cpp, linked in or in the plugin, catches everything.
struct ExpressionApi {
  void* (*create)() noexcept;  // a new parser; nullptr when its constructor failed (out of memory)
  void (*destroy)(void* parser) noexcept;
  // Each returns 0, or nonzero after filling `why`. A variable is read from its address at every
  // evaluation; the address must outlive the parser.
  int (*define_variable)(void* parser, const char* name, double* address,
                         ExpressionFailure* why) noexcept;
  int (*define_constant)(void* parser, const char* name, double value,
                         ExpressionFailure* why) noexcept;
  int (*set_expression)(void* parser, const char* text, ExpressionFailure* why) noexcept;
  // The value, and how many comma-separated values the expression has (`results`).
  int (*evaluate)(const void* parser, double* value, int* results, ExpressionFailure* why) noexcept;
};

// The routines of this program (see above). Throws linalg::MissingComponent when the plugin cannot
// be loaded.
const ExpressionApi& expression_api();

// The table of the muParser linked into the calling object (expression_routines.cpp): what
// expressions_linked.cpp returns and what the plugin hands out.
ExpressionApi linked_expression_routines();

}  // namespace floquet::detail

// The plugin's one exported symbol: its table, in the version of this header.
extern "C" const floquet::detail::ExpressionApi* floquet_expression_api_v1();
