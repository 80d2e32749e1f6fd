// Private to periodic/: one muParser expression, through the table of expression_api.hpp. Owns its
// parser; variables are bound by address (they must outlive it, and must not move).
#pragma once

#include <stdexcept>
#include <string>

#include "expression_api.hpp"

namespace floquet::detail {

// muParser's reason why an expression did not compile or evaluate.
class ExpressionError : public std::runtime_error {
 public:
  explicit ExpressionError(const ExpressionFailure& why)
      : std::runtime_error(why.message),
        unknown_name_(why.kind == failure_unknown_name),
        token_(why.token) {}
  bool unknown_name() const { return unknown_name_; }  // then token() is the name
  const std::string& token() const { return token_; }

 private:
  bool unknown_name_;
  std::string token_;
};

class CompiledExpression {
 public:
  CompiledExpression();  // linalg::MissingComponent when the plugin cannot be loaded
  ~CompiledExpression();
  CompiledExpression(CompiledExpression&& other) noexcept;
  CompiledExpression& operator=(CompiledExpression&& other) noexcept;
  CompiledExpression(const CompiledExpression&) = delete;
  CompiledExpression& operator=(const CompiledExpression&) = delete;

  // Each throws ExpressionError, or std::bad_alloc when muParser ran out of memory. Not
  // thread-safe, evaluate() included: muParser evaluates through buffers of its own and reads the
  // variables from their addresses; give each thread its own expressions.
  void define_variable(const std::string& name, double* address);
  void define_constant(const std::string& name, double value);
  void set(const std::string& text);
  double evaluate() const;  // the first evaluation parses: unknown names are reported here
  int results() const { return results_; }  // values of the last evaluation (1 unless "a, b")

 private:
  const ExpressionApi* api_;
  void* parser_;
  mutable int results_ = 0;
};

}  // namespace floquet::detail
