// The layer boundary between the kernels (lib/) and the periodic layer: kernel exceptions become
// the project's own (LinalgError → NumericalError, std::invalid_argument → InputError).
#pragma once

#include <stdexcept>
#include <utility>

#include "floquet/errors.hpp"
#include "floquet/linalg/errors.hpp"

namespace floquet::detail {

// Calls kernel() and returns its result, translating kernel exceptions. Exceptions a caller wants
// to handle itself (e.g. linalg::NoRealLogarithm) must be caught inside `kernel`.
template <class Kernel>
decltype(auto) translate_kernel_errors(Kernel&& kernel) {
  try {
    return std::forward<Kernel>(kernel)();
  } catch (const linalg::LinalgError& e) {
    throw NumericalError(e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError("", "", e.what());
  }
}

}  // namespace floquet::detail
