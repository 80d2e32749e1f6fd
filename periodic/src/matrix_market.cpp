#include "floquet/matrix_market.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "floquet/errors.hpp"

namespace floquet {

Eigen::MatrixXd read_matrix_market(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw InputError(file, "", "cannot open Matrix Market file");
  std::string line;
  int line_number = 1;
  if (!std::getline(in, line)) throw InputError(file, "", "empty Matrix Market file", 1);
  std::string banner, object, format, field, symmetry;
  {
    std::istringstream header(line);
    header >> banner >> object >> format >> field >> symmetry;
  }
  auto lower = [](std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
  };
  object = lower(object), format = lower(format), field = lower(field), symmetry = lower(symmetry);
  if (banner != "%%MatrixMarket" || object != "matrix")
    throw InputError(file, "", "not a Matrix Market matrix (missing '%%MatrixMarket matrix')", 1);
  if (format != "coordinate" && format != "array")
    throw InputError(file, "", "format '" + format + "' is not coordinate or array", 1);
  if (field != "real" && field != "integer" && field != "double" && field != "pattern")
    throw InputError(file, "", "field '" + field + "' is not supported (real, integer, pattern)",
                     1);
  if (symmetry != "general" && symmetry != "symmetric" && symmetry != "skew-symmetric")
    throw InputError(file, "", "symmetry '" + symmetry + "' is not supported", 1);
  if (format == "array" && symmetry != "general")
    throw InputError(file, "", "only general array files are supported", 1);
  if (field == "pattern" && format == "array")
    throw InputError(file, "", "pattern is only valid for coordinate files", 1);

  auto next_data_line = [&](std::string& out) {
    while (std::getline(in, out)) {
      ++line_number;
      const auto first = out.find_first_not_of(" \t\r");
      if (first == std::string::npos || out[first] == '%') continue;
      return true;
    }
    return false;
  };
  if (!next_data_line(line)) throw InputError(file, "", "missing size line", line_number);
  long rows = 0, cols = 0, entries = 0;
  {
    std::istringstream sizes(line);
    if (format == "coordinate") {
      if (!(sizes >> rows >> cols >> entries) || rows <= 0 || cols <= 0 || entries < 0)
        throw InputError(file, "", "bad size line '" + line + "'", line_number);
    } else if (!(sizes >> rows >> cols) || rows <= 0 || cols <= 0) {
      throw InputError(file, "", "bad size line '" + line + "'", line_number);
    }
  }
  if (rows > 100000 || cols > 100000 || static_cast<double>(rows) * cols > 2.5e8)
    throw InputError(file, "", "matrix too large to hold densely", line_number);
  if (symmetry != "general" && rows != cols)
    throw InputError(file, "", "a symmetric matrix must be square", line_number);

  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(rows, cols);
  auto check_value = [&](double v) {
    if (!std::isfinite(v)) throw InputError(file, "", "non-finite entry", line_number);
  };
  if (format == "array") {
    for (long k = 0; k < rows * cols; ++k) {
      if (!next_data_line(line))
        throw InputError(file, "", "fewer entries than declared", line_number);
      std::istringstream value_in(line);
      double v = 0.0;
      if (!(value_in >> v)) throw InputError(file, "", "bad entry '" + line + "'", line_number);
      check_value(v);
      M(k % rows, k / rows) = v;  // column-major order
    }
  } else {
    for (long k = 0; k < entries; ++k) {
      if (!next_data_line(line))
        throw InputError(file, "", "fewer entries than declared", line_number);
      std::istringstream entry(line);
      long i = 0, j = 0;
      double v = 1.0;
      if (!(entry >> i >> j) || (field != "pattern" && !(entry >> v)))
        throw InputError(file, "", "bad entry '" + line + "'", line_number);
      if (i < 1 || i > rows || j < 1 || j > cols)
        throw InputError(file, "", "index out of range in '" + line + "'", line_number);
      check_value(v);
      M(i - 1, j - 1) += v;
      if (i != j && symmetry == "symmetric") M(j - 1, i - 1) += v;
      if (i != j && symmetry == "skew-symmetric") M(j - 1, i - 1) -= v;
    }
  }
  return M;
}

}  // namespace floquet
