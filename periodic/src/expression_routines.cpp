// muParser behind the table of expression_api.hpp: every exception is caught here and reported
// through ExpressionFailure, since the caller may run on another copy of the C++ runtime.
#include <muParser.h>

#include <cstdio>
#include <exception>
#include <new>

#include "expression_api.hpp"

namespace floquet::detail {
namespace {

void copy_text(const std::string& text, char* out, std::size_t size) {
  std::snprintf(out, size, "%s", text.c_str());
}

void fill(ExpressionFailure* why, ExpressionFailureKind kind, const char* message) {
  why->kind = kind;
  why->token[0] = '\0';
  std::snprintf(why->message, sizeof why->message, "%s", message);
}

// Runs `call`; on any exception fills `why` and returns 1 (nothing may leave the table).
template <class Call>
int guarded(ExpressionFailure* why, Call call) noexcept {
  try {
    call();
    return 0;
  } catch (const mu::Parser::exception_type& error) {
    try {
      why->kind = error.GetCode() == mu::ecUNASSIGNABLE_TOKEN ? failure_unknown_name
                                                              : failure_in_expression;
      copy_text(error.GetToken(), why->token, sizeof why->token);
      copy_text(error.GetMsg(), why->message, sizeof why->message);
    } catch (...) {  // the strings of the message could not be had
      fill(why, failure_out_of_memory, "out of memory");
    }
  } catch (const std::bad_alloc&) {
    fill(why, failure_out_of_memory, "out of memory");
  } catch (const std::exception& error) {
    fill(why, failure_in_expression, error.what());
  } catch (...) {
    fill(why, failure_in_expression, "unknown error in muParser");
  }
  return 1;
}

mu::Parser& parser_of(void* p) {
  return *static_cast<mu::Parser*>(p);
}

// mu::Parser's constructor allocates its tables of functions and operators, and may throw.
void* create() noexcept {
  try {
    return new mu::Parser;
  } catch (...) {
    return nullptr;
  }
}

void destroy(void* p) noexcept {
  delete static_cast<mu::Parser*>(p);
}

int define_variable(void* p, const char* name, double* address, ExpressionFailure* why) noexcept {
  return guarded(why, [&] { parser_of(p).DefineVar(name, address); });
}

int define_constant(void* p, const char* name, double value, ExpressionFailure* why) noexcept {
  return guarded(why, [&] { parser_of(p).DefineConst(name, value); });
}

int set_expression(void* p, const char* text, ExpressionFailure* why) noexcept {
  return guarded(why, [&] { parser_of(p).SetExpr(text); });
}

int evaluate(const void* p, double* value, int* results, ExpressionFailure* why) noexcept {
  return guarded(why, [&] {
    const mu::Parser& parser = *static_cast<const mu::Parser*>(p);
    *value = parser.Eval();
    *results = parser.GetNumResults();
  });
}

}  // namespace

ExpressionApi linked_expression_routines() {
  return {create, destroy, define_variable, define_constant, set_expression, evaluate};
}

}  // namespace floquet::detail
