// The Python module `floquet` (docs/python.md): Floquet exponents, factors, pole placement,
// periodic linearization and the periodic LQR of the C++ library, with numpy arrays in and out.
#include "bindings.hpp"

PYBIND11_MODULE(floquet, m) {
  m.doc() =
      "Linear time-periodic systems x' = A(t) x + B(t) u by Floquet theory (the floquet C++ "
      "library). Errors: floquet.InputError (a ValueError) and floquet.NumericalError (a "
      "RuntimeError), with the library's messages.";
  m.attr("__version__") = FLOQUET_VERSION;
  floquet::python::bind_errors(m);
  floquet::python::bind_periodic_matrix(m);
  floquet::python::bind_exponents(m);
  floquet::python::bind_factors(m);
  floquet::python::bind_placement(m);
  floquet::python::bind_linearize(m);
  floquet::python::bind_lqr(m);
}
