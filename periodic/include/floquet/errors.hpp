// The two kinds of failure the periodic layer reports by exception.
#pragma once

#include <stdexcept>
#include <string>

namespace floquet {

// Bad input: a malformed model file, wrong dimensions, a non-finite number, an impossible request.
// what() is one line: "FILE:LINE: FIELD: REASON" (parts that are unknown are left out).
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string field, std::string reason, int line = 0);
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }  // key path, e.g. "A.harmonics[1].cos"
  const std::string& reason() const { return reason_; }
  int line() const { return line_; }  // 1-based, 0 when unknown

 private:
  std::string file_, field_, reason_;
  int line_;
};

// A numerical method could not deliver a trustworthy result (non-convergence, non-finite values).
class NumericalError : public std::runtime_error {
 public:
  explicit NumericalError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace floquet
