// Exceptions raised by the numerical kernels.
#pragma once

#include <stdexcept>
#include <string>

namespace floquet::linalg {

// A kernel could not produce its result (a LAPACK/SLICOT routine failed to converge, the input has
// a property the method cannot handle). The message names the routine and the reason.
class LinalgError : public std::runtime_error {
 public:
  explicit LinalgError(const std::string& what) : std::runtime_error(what) {}
};

// The matrix has no real principal logarithm (an eigenvalue on the closed negative real axis).
class NoRealLogarithm : public LinalgError {
 public:
  explicit NoRealLogarithm(const std::string& what) : LinalgError(what) {}
};

// A part of the installation a kernel needs could not be loaded (the LAPACK plugin of the
// command-line programs, lib/src/lapack_on_demand.cpp): neither the input's fault nor a numerical
// one. The message names the file and the loader's reason.
class MissingComponent : public std::runtime_error {
 public:
  explicit MissingComponent(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace floquet::linalg
