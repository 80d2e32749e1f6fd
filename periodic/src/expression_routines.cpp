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

// Runs `call`; on an exception fills `why` and returns 1.
template <class Call>
int guarded(ExpressionFailure* why, Call call) {
  try {
    call();
    return 0;
  } catch (const mu::Parser::exception_type& error) {
    why->unknown_name = error.GetCode() == mu::ecUNASSIGNABLE_TOKEN;
    copy_text(error.GetToken(), why->token, sizeof why->token);
    copy_text(error.GetMsg(), why->message, sizeof why->message);
  } catch (const std::exception& error) {
    why->unknown_name = 0;
    why->token[0] = '\0';
    copy_text(error.what(), why->message, sizeof why->message);
  }
  return 1;
}

mu::Parser& parser_of(void* p) {
  return *static_cast<mu::Parser*>(p);
}

void* create() {
  return new (std::nothrow) mu::Parser;
}

void destroy(void* p) {
  delete static_cast<mu::Parser*>(p);
}

int define_variable(void* p, const char* name, double* address, ExpressionFailure* why) {
  return guarded(why, [&] { parser_of(p).DefineVar(name, address); });
}

int define_constant(void* p, const char* name, double value, ExpressionFailure* why) {
  return guarded(why, [&] { parser_of(p).DefineConst(name, value); });
}

int set_expression(void* p, const char* text, ExpressionFailure* why) {
  return guarded(why, [&] { parser_of(p).SetExpr(text); });
}

int evaluate(const void* p, double* value, int* results, ExpressionFailure* why) {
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
