// A Python callable held by C++ code that may run without the GIL (the library's computations
// release it): calls take the GIL, and the last copy gives the reference back under the GIL, so
// that library-side copies and destruction of PeriodicMatrix and NonlinearSystem are safe.
#pragma once

#include <memory>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Dense>

namespace floquet::python {

namespace py = pybind11;

// The array's values as a rows×cols matrix (a 1-D array of rows·cols values, or a scalar when both
// are 1, is accepted too); otherwise an InputError naming `what` and the shape it got.
Eigen::MatrixXd matrix_from_array(const py::array_t<double>& array, Eigen::Index rows,
                                  Eigen::Index cols, const std::string& what);

class PythonCallable {
 public:
  explicit PythonCallable(py::function function)
      : function_(new py::function(std::move(function)), [](py::function* f) {
          py::gil_scoped_acquire gil;
          delete f;
        }) {}

  // f(args...) as a rows×cols matrix (see matrix_from_array), all under the GIL: the Python
  // value must not outlive it. A Python exception raised by f is carried through the library to
  // the caller by pybind11 (error_already_set).
  template <class... Args>
  Eigen::MatrixXd call(Eigen::Index rows, Eigen::Index cols, const std::string& what,
                       Args&&... args) const {
    py::gil_scoped_acquire gil;
    const py::object value = (*function_)(std::forward<Args>(args)...);
    return matrix_from_array(
        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value), rows, cols,
        what);
  }

 private:
  std::shared_ptr<py::function> function_;
};

}  // namespace floquet::python
