#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "floquet/errors.hpp"
#include "floquet/pole_placement.hpp"

namespace floquet::python {
namespace {

// A and B from a model file's path (B its B) or given as PeriodicMatrix objects.
std::pair<PeriodicMatrix, PeriodicMatrix> system_matrices(const py::object& path_or_A,
                                                          const py::object& B) {
  if (is_path(path_or_A)) {
    const Model model = load_model_argument(path_or_A);
    if (!model.B) throw InputError("", "B", "the model has no B matrix: placement needs inputs");
    if (!B.is_none())
      throw InputError("", "B", "give B either in the model file or here, not both");
    return {model.A, *model.B};
  }
  const PeriodicMatrix A = matrix_or_model_a(path_or_A);
  if (B.is_none()) throw InputError("", "B", "is required when A is a PeriodicMatrix");
  return {A, matrix_argument(B, A.period(), "B")};
}

PlacementResult place(const py::object& path_or_A, const py::object& B,
                      std::vector<std::complex<double>> exponents, std::vector<int> modes, int grid,
                      double tol, int harmonics) {
  const auto [A_matrix, B_matrix] = system_matrices(path_or_A, B);
  PlacementRequest request{std::move(exponents), std::move(modes)};
  PlacementOptions options;
  options.grid = grid;
  options.factors.tolerance = tol;
  options.harmonics = harmonics;
  py::gil_scoped_release release;
  return place_exponents(A_matrix, B_matrix, request, options);
}

}  // namespace

void bind_placement(py::module_& m) {
  py::class_<PlacementResult, Outcome>(m, "PlacementResult",
                                       "u = K_x(t) x places the controlled modes' exponents")
      .def_readonly("controlled_modes", &PlacementResult::controlled_modes)
      .def_readonly("J", &PlacementResult::J)
      .def_readonly("J_controlled", &PlacementResult::J_controlled)
      .def_readonly("grid_times", &PlacementResult::grid_times)
      .def_property_readonly(
          "gains", [](const PlacementResult& r) { return stacked(r.gains); },
          "K_x(t_k), an array (N, inputs, states)")
      .def_readonly("gain", &PlacementResult::gain, "K_x(t) exactly (a PeriodicMatrix)")
      .def_readonly("gain_fit", &PlacementResult::gain_fit)
      .def_readonly("gain_fit_residual", &PlacementResult::gain_fit_residual)
      .def_readonly("conditioning", &PlacementResult::conditioning)
      .def_readonly("expected", &PlacementResult::expected)
      .def_readonly("achieved", &PlacementResult::achieved)
      .def_readonly("largest_deviation", &PlacementResult::largest_deviation)
      .def("brief_report", &PlacementResult::brief_report)
      .def("__repr__", [](const PlacementResult& r) {
        return "<floquet.PlacementResult " + r.brief_report() + ">";
      });
  const PlacementOptions defaults;
  m.def("place", &place, py::arg("path_or_A"), py::arg("B") = py::none(), py::kw_only(),
        py::arg("exponents"), py::arg("modes") = std::vector<int>{}, py::arg("grid") = 0,
        py::arg("tol") = defaults.factors.tolerance, py::arg("harmonics") = defaults.harmonics,
        "Modal pole placement u = K_x(t) x (closed loop A + B K_x) of a model file with B, or of "
        "A and B; exponents: one per input (complex ones with their conjugates); modes: the "
        "FloquetFactors block indices to move (default: the least stable).");
}

}  // namespace floquet::python
