// Private to periodic/: the compiled muParser expressions of a parametric model file's matrix
// entries, with the parameter storage they are bound to. Each expression is compiled once when the
// file is read; evaluate() sets the parameters and evaluates every expression (under a mutex, since
// muParser binds the variables by address and evaluates through internal buffers).
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "compiled_expression.hpp"

namespace floquet::detail {

// Where an expression's value goes: the matrix ("A", "B", "C"), its piece, the entry.
struct EntryPlace {
  enum class Piece { constant, cos, sin, sample };
  std::string matrix;
  Piece piece = Piece::constant;
  int index = 0;  // the harmonic order (cos, sin) or the sample number (sample)
  Eigen::Index row = 0, col = 0;
};

class ModelExpressions {
 public:
  explicit ModelExpressions(std::string source) : source_(std::move(source)) {}
  ModelExpressions(const ModelExpressions&) = delete;
  ModelExpressions& operator=(const ModelExpressions&) = delete;

  // Once, before any add(): the parameters in file order and their defaults.
  void set_parameters(std::vector<std::string> names, std::vector<double> defaults);
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<double>& defaults() const { return defaults_; }
  bool has_parameters() const { return !names_.empty(); }

  // Compiles `expression` (the entry at `place`, key path `field`, on `line`), evaluates it at the
  // defaults and returns that value. InputError naming the entry and the expression when it does
  // not compile (e.g. an unknown name) or is not finite at the defaults.
  double add(const EntryPlace& place, const std::string& field, int line,
             const std::string& expression);

  std::size_t size() const { return entries_.size(); }
  const EntryPlace& place(std::size_t k) const { return entries_[k].place; }

  // The value of every expression (in add() order) at `values` (one per parameter, finite; the
  // caller checks). InputError naming the entry when one is not finite there. Thread-safe.
  std::vector<double> evaluate(const std::vector<double>& values) const;

 private:
  struct Entry {
    EntryPlace place;
    std::string field, expression;
    int line = 0;
    CompiledExpression compiled;
  };

  std::string values_text(const std::vector<double>& values) const;

  std::string source_;
  std::vector<std::string> names_;
  std::vector<double> defaults_;
  std::unique_ptr<double[]> variables_;  // one per parameter; every expression is bound to them
  std::vector<Entry> entries_;
  mutable std::mutex mutex_;
};

}  // namespace floquet::detail
