// The pieces of the Python module `floquet`: one bind_* function per concept (module.cpp calls
// them in order) and the argument conversions they share (arguments.cpp).
#pragma once

#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Dense>

#include "floquet/model_file.hpp"
#include "floquet/periodic_matrix.hpp"
#include "floquet/step_rules.hpp"

namespace floquet::python {

namespace py = pybind11;

void bind_errors(py::module_& m);  // InputError (ValueError), NumericalError (RuntimeError)
void bind_periodic_matrix(py::module_& m);  // PeriodicMatrix, Outcome
void bind_exponents(py::module_& m);        // exponents(), ExponentResult
void bind_factors(py::module_& m);          // factors(), FloquetFactors
void bind_placement(py::module_& m);        // place(), PlacementResult
void bind_linearize(py::module_& m);        // linearize(), Linearization
void bind_lqr(py::module_& m);              // lqr(), LqrResult

// True for a str or an os.PathLike (a model file's path).
bool is_path(const py::handle& object);
// Loads the model file named by a str or os.PathLike.
Model load_model_argument(const py::handle& path);
// A PeriodicMatrix argument, or the A(t) of the model file it names.
PeriodicMatrix matrix_or_model_a(const py::handle& path_or_matrix);
// A PeriodicMatrix given as such; a 2-D array is the constant matrix of `period`.
PeriodicMatrix matrix_argument(const py::handle& value, double period, const std::string& name);
StepRule rule_argument(const std::string& method);

// A stack of equally shaped matrices as one numpy array of shape (count, rows, cols).
py::array stacked(const std::vector<Eigen::MatrixXd>& matrices);

}  // namespace floquet::python
