#include "compiled_expression.hpp"

#include <new>
#include <utility>

namespace floquet::detail {
namespace {

void check(int status, const ExpressionFailure& why) {
  if (status == 0) return;
  if (why.kind == failure_out_of_memory) throw std::bad_alloc();  // exit 1, as elsewhere
  throw ExpressionError(why);
}

}  // namespace

CompiledExpression::CompiledExpression() : api_(&expression_api()), parser_(api_->create()) {
  if (parser_ == nullptr) throw std::bad_alloc();
}

CompiledExpression::~CompiledExpression() {
  if (parser_ != nullptr) api_->destroy(parser_);
}

CompiledExpression::CompiledExpression(CompiledExpression&& other) noexcept
    : api_(other.api_), parser_(std::exchange(other.parser_, nullptr)), results_(other.results_) {}

CompiledExpression& CompiledExpression::operator=(CompiledExpression&& other) noexcept {
  std::swap(api_, other.api_);
  std::swap(parser_, other.parser_);
  std::swap(results_, other.results_);
  return *this;
}

void CompiledExpression::define_variable(const std::string& name, double* address) {
  ExpressionFailure why;  // filled on failure only
  check(api_->define_variable(parser_, name.c_str(), address, &why), why);
}

void CompiledExpression::define_constant(const std::string& name, double value) {
  ExpressionFailure why;
  check(api_->define_constant(parser_, name.c_str(), value, &why), why);
}

void CompiledExpression::set(const std::string& text) {
  ExpressionFailure why;
  check(api_->set_expression(parser_, text.c_str(), &why), why);
}

double CompiledExpression::evaluate() const {
  double value = 0.0;
  ExpressionFailure why;
  check(api_->evaluate(parser_, &value, &results_, &why), why);
  return value;
}

}  // namespace floquet::detail
