#include "bindings.hpp"
#include "floquet/errors.hpp"

namespace floquet::python {

// floquet::Error's two kinds become Python exceptions with the same one-line message: InputError
// derives from ValueError (bad input, what the CLIs exit 2 for) and NumericalError from
// RuntimeError (exit 1); any other floquet::Error is a plain RuntimeError.
void bind_errors(py::module_& m) {
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<NumericalError> numerical_error(m, "NumericalError", PyExc_RuntimeError);
  input_error.doc() = "Bad input (a malformed model file, wrong shapes, an impossible request).";
  numerical_error.doc() = "A method could not deliver a trustworthy result.";
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const NumericalError& e) {
      PyErr_SetString(numerical_error.ptr(), e.what());
    } catch (const Error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
}

}  // namespace floquet::python
