#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "floquet/errors.hpp"
#include "floquet/status.hpp"
#include "python_callable.hpp"

namespace floquet::python {
namespace {

std::string shape_text(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t d = 0; d < array.ndim(); ++d)
    text += (d ? ", " : "") + std::to_string(array.shape(d));
  return text + (array.ndim() == 1 ? ",)" : ")");
}

// (order, cos, sin) tuples, as the model files' harmonics: list.
std::vector<Harmonic> harmonic_terms(const std::vector<py::tuple>& terms) {
  std::vector<Harmonic> out;
  for (const py::tuple& term : terms) {
    if (term.size() != 3)
      throw InputError("", "harmonics", "each term must be a tuple (order, cos, sin)");
    out.push_back(
        {term[0].cast<int>(), term[1].cast<Eigen::MatrixXd>(), term[2].cast<Eigen::MatrixXd>()});
  }
  return out;
}

// A list of 2-D arrays or one 3-D array (count, rows, cols).
std::vector<Eigen::MatrixXd> sample_list(const py::handle& samples) {
  const py::array_t<double> all = py::array_t<double, py::array::forcecast>::ensure(samples);
  if (all && all.ndim() == 3) {
    std::vector<Eigen::MatrixXd> out;
    for (py::ssize_t k = 0; k < all.shape(0); ++k)
      out.push_back(py::array_t<double>(all[py::int_(k)]).cast<Eigen::MatrixXd>());
    return out;
  }
  return samples.cast<std::vector<Eigen::MatrixXd>>();
}

Interpolation interpolation_argument(const std::string& name) {
  if (name == "trigonometric") return Interpolation::trigonometric;
  if (name == "piecewise_constant") return Interpolation::piecewise_constant;
  throw InputError("", "interpolation",
                   "must be \"trigonometric\" or \"piecewise_constant\", got \"" + name + "\"");
}

PeriodicMatrix from_callable(py::function f, Eigen::Index n, double period,
                             std::optional<Eigen::Index> cols, std::vector<double> breakpoints) {
  const Eigen::Index columns = cols.value_or(n);
  const PythonCallable callable(std::move(f));
  PeriodicMatrix::Function function = [callable, n, columns](double t) {
    return callable.call(n, columns, "from_callable: f(t)", t);
  };
  return PeriodicMatrix::callable(period, n, columns, std::move(function), std::move(breakpoints));
}

std::vector<py::tuple> harmonics_of(const PeriodicMatrix& A) {
  std::vector<py::tuple> out;
  for (const Harmonic& h : A.harmonics())
    out.push_back(py::make_tuple(h.order, h.cos, h.sin));
  return out;
}

void bind_outcome(py::module_& m) {
  py::class_<Outcome>(m, "Outcome", "What every result carries: status and warnings.")
      .def_property_readonly("status", [](const Outcome& o) { return to_string(o.status); })
      .def_readonly("warnings", &Outcome::warnings)
      .def_property_readonly("converged", &Outcome::converged)
      .def_property_readonly("is_usable", &Outcome::is_usable);
}

}  // namespace

Eigen::MatrixXd matrix_from_array(const py::array_t<double>& array, Eigen::Index rows,
                                  Eigen::Index cols, const std::string& what) {
  if (!array) throw InputError("", what, "must return an array of numbers");
  const bool exact = array.ndim() == 2 && array.shape(0) == rows && array.shape(1) == cols;
  const bool flat = array.size() == rows * cols && array.ndim() <= 1;
  if (!exact && !flat)
    throw InputError("", what,
                     "must return a " + std::to_string(rows) + "x" + std::to_string(cols) +
                         " array, got shape " + shape_text(array));
  Eigen::MatrixXd out(rows, cols);
  const double* data = array.data();
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j)
      out(i, j) = data[i * cols + j];  // C order
  return out;
}

namespace {

// The four ways to make one.
void bind_constructors(py::class_<PeriodicMatrix>& c) {
  c.def_static(
       "harmonic",
       [](const Eigen::MatrixXd& constant, const std::vector<py::tuple>& terms, double period) {
         return PeriodicMatrix::harmonic(period, constant, harmonic_terms(terms));
       },
       py::arg("constant"), py::arg("harmonics") = std::vector<py::tuple>{}, py::kw_only(),
       py::arg("period"),
       "A(t) = constant + sum_k cos_k cos(k w t) + sin_k sin(k w t), w = 2 pi / period; "
       "harmonics: [(order, cos, sin), ...]")
      .def_static(
          "constant",
          [](const Eigen::MatrixXd& value, double period) {
            return PeriodicMatrix::constant(period, value);
          },
          py::arg("value"), py::kw_only(), py::arg("period"))
      .def_static(
          "samples",
          [](const py::object& samples, double period, const std::string& how) {
            return PeriodicMatrix::sampled(period, sample_list(samples),
                                           interpolation_argument(how));
          },
          py::arg("samples"), py::kw_only(), py::arg("period"),
          py::arg("interpolation") = "trigonometric",
          "N samples at t_j = j P / N (a list of arrays or an array (N, rows, cols)); "
          "interpolation 'trigonometric' or 'piecewise_constant'")
      .def_static("from_callable", &from_callable, py::arg("f"), py::arg("n"), py::arg("period"),
                  py::arg("cols") = py::none(), py::arg("breakpoints") = std::vector<double>{},
                  "f(t) -> an n x n array (n x cols when cols is given), called for t in [0, P)");
}

}  // namespace

void bind_periodic_matrix(py::module_& m) {
  bind_outcome(m);
  py::class_<PeriodicMatrix> c(m, "PeriodicMatrix",
                               "A(t + P) = A(t): harmonic, sampled or callable.");
  bind_constructors(c);
  c.def_property_readonly("period", &PeriodicMatrix::period)
      .def_property_readonly(
          "shape", [](const PeriodicMatrix& A) { return py::make_tuple(A.rows(), A.cols()); })
      .def_property_readonly("form",
                             [](const PeriodicMatrix& A) {
                               const char* names[] = {"harmonic", "sampled", "callable"};
                               return std::string(names[static_cast<int>(A.form())]);
                             })
      .def_property_readonly("harmonics", &harmonics_of, "[(order, cos, sin), ...] of the series")
      .def_property_readonly("constant_term", &PeriodicMatrix::constant_term)
      .def(
          "__call__", [](const PeriodicMatrix& A, double t) { return A(t); }, py::arg("t"))
      .def("mean", &PeriodicMatrix::mean, "the period average (1/P) integral of A dt")
      .def("__repr__", [](const PeriodicMatrix& A) {
        return "<floquet.PeriodicMatrix " + std::to_string(A.rows()) + "x" +
               std::to_string(A.cols()) + ", period " +
               py::repr(py::float_(A.period())).cast<std::string>() + ">";
      });
}

}  // namespace floquet::python
