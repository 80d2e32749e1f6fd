#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "floquet/errors.hpp"
#include "floquet/periodic_riccati.hpp"

namespace floquet::python {
namespace {

// A, B and the cost block Q, R of a model file (Q = I, R = I without one, as `floquet lqr`).
RiccatiProblem model_problem(const py::object& path, std::vector<std::string>& warnings) {
  const Model model = load_model_argument(path);
  if (!model.B) throw InputError("", "B", "the model has no B matrix: LQR needs inputs");
  if (model.cost) return {model.A, *model.B, model.cost->Q, *model.cost->R};
  const Eigen::Index n = model.A.rows(), m = model.B->cols();
  warnings.push_back("the model has no cost: block; using Q = I and R = I");
  return {model.A, *model.B,
          PeriodicMatrix::constant(model.period, Eigen::MatrixXd::Identity(n, n)),
          PeriodicMatrix::constant(model.period, Eigen::MatrixXd::Identity(m, m))};
}

LqrResult lqr(const py::object& path_or_A, const py::object& B, const py::object& Q,
              const py::object& R, int steps, const std::string& method) {
  std::vector<std::string> warnings;
  RiccatiProblem problem;
  if (is_path(path_or_A)) {
    if (!B.is_none() || !Q.is_none() || !R.is_none())
      throw InputError("", "lqr", "give B, Q and R either in the model file or here, not both");
    problem = model_problem(path_or_A, warnings);
  } else {
    if (B.is_none() || Q.is_none() || R.is_none())
      throw InputError("", "lqr", "B, Q and R are required when A is a PeriodicMatrix");
    const PeriodicMatrix A = matrix_or_model_a(path_or_A);
    problem = {A, matrix_argument(B, A.period(), "B"), matrix_argument(Q, A.period(), "Q"),
               matrix_argument(R, A.period(), "R")};
  }
  RiccatiOptions options;
  options.stepping.steps = steps;
  options.stepping.rule = rule_argument(method);
  LqrResult result;
  {
    py::gil_scoped_release release;
    result = periodic_lqr(problem, options);
  }
  for (std::string& w : warnings)
    result.warn(std::move(w));
  return result;
}

}  // namespace

void bind_lqr(py::module_& m) {
  py::class_<LqrResult, Outcome>(m, "LqrResult",
                                 "u = K(t) x, K = -R^-1 B^T X (closed loop A + B K)")
      .def_property_readonly("grid", [](const LqrResult& r) { return r.riccati.grid; })
      .def_property_readonly(
          "X", [](const LqrResult& r) { return stacked(r.riccati.X); },
          "X(t_k), an array (steps, n, n)")
      .def_property_readonly(
          "K", [](const LqrResult& r) { return stacked(r.riccati.K); },
          "K(t_k), an array (steps, m, n)")
      .def_readonly("gain", &LqrResult::gain, "K(t), a PeriodicMatrix")
      .def_readonly("closed_loop", &LqrResult::closed_loop, "the closed-loop ExponentResult")
      .def_property_readonly("riccati_residual",
                             [](const LqrResult& r) { return r.riccati.residual; })
      .def("brief_report", &LqrResult::brief_report)
      .def("__repr__",
           [](const LqrResult& r) { return "<floquet.LqrResult " + r.brief_report() + ">"; });
  const RiccatiOptions defaults;
  m.def("lqr", &lqr, py::arg("path_or_A"), py::arg("B") = py::none(), py::arg("Q") = py::none(),
        py::arg("R") = py::none(), py::kw_only(), py::arg("steps") = defaults.stepping.steps,
        py::arg("method") = "magnus6",
        "The periodic LQR of a model file (its cost: block, or Q = I, R = I with a warning) or of "
        "A, B, Q, R (PeriodicMatrix objects or constant 2-D arrays).");
}

}  // namespace floquet::python
