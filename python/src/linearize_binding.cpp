#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "floquet/errors.hpp"
#include "floquet/linearize.hpp"
#include "floquet/nonlinear_model_file.hpp"
#include "python_callable.hpp"

namespace floquet::python {
namespace {

// f(x, u, t) and u*(t) given as Python callables.
NonlinearSystem python_system(py::function f, Eigen::Index n, Eigen::Index m, double period,
                              const py::object& nominal_input) {
  NonlinearSystem system;
  system.period = period;
  system.states = n;
  system.inputs = m;
  const PythonCallable rhs(std::move(f));
  system.rhs = [rhs, n](const Eigen::VectorXd& x, const Eigen::VectorXd& u, double t) {
    return Eigen::VectorXd(rhs.call(n, 1, "linearize: f(x, u, t)", x, u, t));
  };
  if (!nominal_input.is_none()) {
    const PythonCallable input(nominal_input.cast<py::function>());
    system.nominal_input = [input, m](double t) {
      return Eigen::VectorXd(input.call(m, 1, "linearize: nominal_input(t)", t));
    };
  }
  return system;
}

Linearization linearize_system(const py::object& path_or_f, std::optional<Eigen::Index> n,
                               Eigen::Index m, std::optional<double> period,
                               std::optional<Eigen::VectorXd> guess,
                               const py::object& nominal_input, int phases, int harmonics,
                               const std::string& method) {
  LinearizationOptions options;
  options.phases = phases;
  options.harmonics = harmonics;
  if (method == "averaged_perturbation")
    options.method = JacobianMethod::averaged_perturbation;
  else if (method != "central")
    throw InputError("", "method", "must be \"central\" or \"averaged_perturbation\"");
  if (is_path(path_or_f)) {
    const std::string file = py::str(py::module_::import("os").attr("fspath")(path_or_f));
    py::gil_scoped_release release;
    const NonlinearModel model = load_nonlinear_model(file);
    return linearize(model.system, guess.value_or(model.guess), options);
  }
  if (!n || !period || !guess)
    throw InputError("", "linearize", "n, period and guess are required with a callable f");
  const NonlinearSystem system =
      python_system(path_or_f.cast<py::function>(), *n, m, *period, nominal_input);
  py::gil_scoped_release release;
  return linearize(system, *guess, options);
}

}  // namespace

void bind_linearize(py::module_& m) {
  py::class_<Linearization, Outcome>(m, "Linearization",
                                     "dx' = A(t) dx + B(t) du about the periodic steady state")
      .def_readonly("A", &Linearization::A)
      .def_readonly("B", &Linearization::B)
      .def_readonly("A_mean", &Linearization::A_mean)
      .def_readonly("phase_times", &Linearization::phase_times)
      .def_property_readonly(
          "orbit",
          [](const Linearization& l) {
            Eigen::MatrixXd states(static_cast<Eigen::Index>(l.orbit.size()),
                                   l.orbit.empty() ? 0 : l.orbit.front().size());
            for (std::size_t i = 0; i < l.orbit.size(); ++i)
              states.row(static_cast<Eigen::Index>(i)) = l.orbit[i].transpose();
            return states;
          },
          "x*(t_i), an array (phases, n)")
      .def_property_readonly("A_samples",
                             [](const Linearization& l) { return stacked(l.A_samples); })
      .def_property_readonly("initial_state",
                             [](const Linearization& l) { return l.steady_state.initial_state; })
      .def_readonly("A_fit_residual", &Linearization::A_fit_residual)
      .def_readonly("B_fit_residual", &Linearization::B_fit_residual)
      .def_readonly("aliasing_change", &Linearization::aliasing_change)
      .def("brief_report", &Linearization::brief_report)
      .def("__repr__", [](const Linearization& l) {
        return "<floquet.Linearization " + l.brief_report() + ">";
      });
  const LinearizationOptions defaults;
  m.def("linearize", &linearize_system, py::arg("path_or_f"), py::kw_only(),
        py::arg("n") = py::none(), py::arg("m") = 0, py::arg("period") = py::none(),
        py::arg("guess") = py::none(), py::arg("nominal_input") = py::none(),
        py::arg("phases") = defaults.phases, py::arg("harmonics") = defaults.harmonics,
        py::arg("method") = "central",
        "Linearizes x' = f(x, u, t) (a floquet-nonlinear/1 file's path, or a callable f(x, u, t) "
        "with n, period, guess and optionally m and nominal_input(t)) about its periodic orbit.");
}

}  // namespace floquet::python
