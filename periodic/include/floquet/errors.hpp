// The project's exception hierarchy: floquet::Error, and its two kinds of failure, InputError (exit
// code 2 in the CLIs) and NumericalError (exit code 1). The kernels of lib/ throw their own
// linalg::LinalgError and std::invalid_argument; the periodic layer translates them at its
// boundary (translate_kernel_errors), so callers above it see only these types.
#pragma once

#include <stdexcept>
#include <string>

namespace floquet {

// Base of every exception the periodic and vehicle layers throw.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

// Bad input: a malformed model file, wrong dimensions, a non-finite number, an impossible request.
// what() is one line: "FILE:LINE: FIELD: REASON" (parts that are unknown are left out).
class InputError : public Error {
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
class NumericalError : public Error {
 public:
  explicit NumericalError(const std::string& what) : Error(what) {}
};

}  // namespace floquet
