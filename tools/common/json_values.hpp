// JSON encodings of the library's values shared by the CLI commands.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "floquet/periodic_matrix.hpp"
#include "json_writer.hpp"

namespace floquet::cli {

// A matrix as row-major nested lists, one row per line.
void write_matrix(JsonWriter& w, const Eigen::MatrixXd& M);
// [[re, im], ...]
void write_complex_list(JsonWriter& w, const Eigen::VectorXcd& values);
// [x, ...]
void write_real_list(JsonWriter& w, const Eigen::VectorXd& values);
// [true, false, ...]
void write_flag_list(JsonWriter& w, const std::vector<bool>& values);

// A complex number for the tables: "re" or "re + imi" with `digits` significant digits (%g).
std::string complex_text(std::complex<double> z, int digits);
// {"constant": M, "harmonics": [{"order": k, "cos": M, "sin": M}, ...]} without the closing brace
// of the enclosing object, so that callers can add keys (period, residual) around it.
void write_harmonic_terms(JsonWriter& w, const PeriodicMatrix& series);

// ["...", ...]
void write_string_list(JsonWriter& w, const std::vector<std::string>& values);

}  // namespace floquet::cli
