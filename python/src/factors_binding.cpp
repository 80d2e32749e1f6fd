#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "floquet/floquet_factors.hpp"

namespace floquet::python {
namespace {

FloquetFactors factors(const py::object& path_or_matrix, double tol, const std::string& method,
                       int steps, int grid, int harmonics) {
  const PeriodicMatrix A = matrix_or_model_a(path_or_matrix);
  FloquetFactorOptions options;
  options.tolerance = tol;
  options.rule = rule_argument(method);
  options.steps = steps;
  options.grid = grid;
  options.harmonics = harmonics;
  py::gil_scoped_release release;
  return compute_floquet_factors(A, options);
}

}  // namespace

void bind_factors(py::module_& m) {
  py::class_<FloquetFactors, Outcome>(m, "FloquetFactors",
                                      "Phi(t, 0) = F(t) exp(J t) F(0)^-1, F(t + P) = F(t) D")
      .def_property_readonly("J", &FloquetFactors::J)
      .def_property_readonly("F0", &FloquetFactors::F0)
      .def_property_readonly("exponents", &FloquetFactors::exponents)
      .def_property_readonly("is_modal", &FloquetFactors::is_modal)
      .def_property_readonly("periodicity",
                             [](const FloquetFactors& f) { return to_string(f.periodicity()); })
      .def_property_readonly("signature", &FloquetFactors::signature, "the diagonal of D")
      .def_property_readonly("grid_times", &FloquetFactors::grid_times)
      .def_property_readonly("grid_values",
                             [](const FloquetFactors& f) { return stacked(f.grid_values()); })
      .def("F", &FloquetFactors::F, py::arg("t"))
      .def("F_inverse", &FloquetFactors::F_inverse, py::arg("t"))
      .def_property_readonly("inverse_fit", &FloquetFactors::inverse_fit)
      .def_property_readonly("inverse_fit_residual", &FloquetFactors::inverse_fit_residual)
      .def_property_readonly("closure_residual", &FloquetFactors::closure_residual)
      .def_property_readonly("eigenvector_condition", &FloquetFactors::eigenvector_condition)
      .def_property_readonly("steps", &FloquetFactors::steps)
      .def("brief_report", &FloquetFactors::brief_report)
      .def("__repr__", [](const FloquetFactors& f) {
        return "<floquet.FloquetFactors " + f.brief_report() + ">";
      });
  const FloquetFactorOptions defaults;
  m.def("factors", &factors, py::arg("path_or_matrix"), py::kw_only(),
        py::arg("tol") = defaults.tolerance, py::arg("method") = "magnus6", py::arg("steps") = 0,
        py::arg("grid") = 0, py::arg("harmonics") = defaults.harmonics,
        "Real Floquet factors F(t), J of A(t) (a PeriodicMatrix or a model file's path).");
}

}  // namespace floquet::python
