#include <pybind11/eigen.h>

#include "bindings.hpp"
#include "floquet/errors.hpp"

namespace floquet::python {

bool is_path(const py::handle& object) {
  const py::object path_like = py::module_::import("os").attr("PathLike");
  return py::isinstance<py::str>(object) || py::isinstance(object, path_like);
}

Model load_model_argument(const py::handle& path) {
  const std::string file = py::str(py::module_::import("os").attr("fspath")(path));
  py::gil_scoped_release release;
  return load_model(file);
}

PeriodicMatrix matrix_or_model_a(const py::handle& path_or_matrix) {
  if (is_path(path_or_matrix)) return load_model_argument(path_or_matrix).A;
  if (py::isinstance<PeriodicMatrix>(path_or_matrix)) return path_or_matrix.cast<PeriodicMatrix>();
  throw InputError("", "path_or_matrix",
                   "must be a model file's path or a floquet.PeriodicMatrix, got " +
                       std::string(py::str(py::type::handle_of(path_or_matrix).attr("__name__"))));
}

PeriodicMatrix matrix_argument(const py::handle& value, double period, const std::string& name) {
  if (py::isinstance<PeriodicMatrix>(value)) return value.cast<PeriodicMatrix>();
  const py::array_t<double, py::array::c_style | py::array::forcecast> array =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!array || array.ndim() != 2)
    throw InputError("", name, "must be a floquet.PeriodicMatrix or a 2-D array");
  return PeriodicMatrix::constant(period, array.cast<Eigen::MatrixXd>());
}

StepRule rule_argument(const std::string& method) {
  return parse_step_rule(method);
}

py::array stacked(const std::vector<Eigen::MatrixXd>& matrices) {
  const py::ssize_t rows = matrices.empty() ? 0 : matrices.front().rows();
  const py::ssize_t cols = matrices.empty() ? 0 : matrices.front().cols();
  py::array_t<double> out({static_cast<py::ssize_t>(matrices.size()), rows, cols});
  auto view = out.mutable_unchecked<3>();
  for (std::size_t k = 0; k < matrices.size(); ++k)
    for (py::ssize_t i = 0; i < rows; ++i)
      for (py::ssize_t j = 0; j < cols; ++j)
        view(static_cast<py::ssize_t>(k), i, j) = matrices[k](i, j);
  return out;
}

}  // namespace floquet::python
