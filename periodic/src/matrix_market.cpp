#include "floquet/matrix_market.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "floquet/errors.hpp"
#include "floquet/input_limits.hpp"

namespace floquet {
namespace {

// The banner's fields, lower-cased and checked.
struct Banner {
  std::string format, field, symmetry;
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

Banner read_banner(const std::string& line, const std::string& file) {
  std::string banner, object;
  Banner b;
  std::istringstream header(line);
  header >> banner >> object >> b.format >> b.field >> b.symmetry;
  object = lower(object), b.format = lower(b.format), b.field = lower(b.field);
  b.symmetry = lower(b.symmetry);
  if (banner != "%%MatrixMarket" || object != "matrix")
    throw InputError(file, "", "not a Matrix Market matrix (missing '%%MatrixMarket matrix')", 1);
  if (b.format != "coordinate" && b.format != "array")
    throw InputError(file, "", "format '" + b.format + "' is not coordinate or array", 1);
  if (b.field != "real" && b.field != "integer" && b.field != "double" && b.field != "pattern")
    throw InputError(file, "", "field '" + b.field + "' is not supported (real, integer, pattern)",
                     1);
  if (b.symmetry != "general" && b.symmetry != "symmetric" && b.symmetry != "skew-symmetric")
    throw InputError(file, "", "symmetry '" + b.symmetry + "' is not supported", 1);
  if (b.format == "array" && b.symmetry != "general")
    throw InputError(file, "", "only general array files are supported", 1);
  if (b.field == "pattern" && b.format == "array")
    throw InputError(file, "", "pattern is only valid for coordinate files", 1);
  return b;
}

// The data lines of a Matrix Market file (comments and blank lines skipped), with line numbers
// for the messages.
class DataLines {
 public:
  DataLines(std::istream& in, std::string file) : in_(in), file_(std::move(file)) {}
  bool next(std::string& out) {
    while (std::getline(in_, out)) {
      ++line_number_;
      input_limits::check_line(out, file_, line_number_);
      const auto first = out.find_first_not_of(" \t\r");
      if (first == std::string::npos || out[first] == '%') continue;
      return true;
    }
    return false;
  }
  // The next data line, or "fewer entries than declared".
  const std::string& entry() {
    if (!next(line_)) fail("fewer entries than declared");
    return line_;
  }
  [[noreturn]] void fail(const std::string& reason) const {
    throw InputError(file_, "", reason, line_number_);
  }
  void check_value(double v) const {
    if (!std::isfinite(v)) fail("non-finite entry");
  }

 private:
  std::istream& in_;
  std::string file_, line_;
  int line_number_ = 1;
};

// The size line: rows, columns and (coordinate format) the entry count.
void read_sizes(DataLines& lines, const Banner& b, long& rows, long& cols, long& entries) {
  std::string line;
  if (!lines.next(line)) lines.fail("missing size line");
  std::istringstream sizes(line);
  if (b.format == "coordinate") {
    if (!(sizes >> rows >> cols >> entries) || rows <= 0 || cols <= 0 || entries < 0)
      lines.fail("bad size line '" + line + "'");
  } else if (!(sizes >> rows >> cols) || rows <= 0 || cols <= 0) {
    lines.fail("bad size line '" + line + "'");
  }
  // Checked before anything is allocated: a three-line file may declare any size.
  if (static_cast<double>(rows) * static_cast<double>(cols) > input_limits::matrix_entries)
    lines.fail("a " + std::to_string(rows) + "x" + std::to_string(cols) +
               " matrix exceeds the limit of " +
               std::to_string(static_cast<long>(input_limits::matrix_entries)) + " entries");
  if (static_cast<double>(entries) > input_limits::matrix_entries)
    lines.fail(std::to_string(entries) + " entries exceed the limit of " +
               std::to_string(static_cast<long>(input_limits::matrix_entries)));
  if (b.symmetry != "general" && rows != cols) lines.fail("a symmetric matrix must be square");
}

void read_array(DataLines& lines, Eigen::MatrixXd& M) {
  const long rows = M.rows();
  for (long k = 0; k < rows * M.cols(); ++k) {
    const std::string& line = lines.entry();
    std::istringstream value_in(line);
    double v = 0.0;
    if (!(value_in >> v)) lines.fail("bad entry '" + line + "'");
    lines.check_value(v);
    M(k % rows, k / rows) = v;  // column-major order
  }
}

void read_coordinates(DataLines& lines, const Banner& b, long entries, Eigen::MatrixXd& M) {
  for (long k = 0; k < entries; ++k) {
    const std::string& line = lines.entry();
    std::istringstream entry(line);
    long i = 0, j = 0;
    double v = 1.0;
    if (!(entry >> i >> j) || (b.field != "pattern" && !(entry >> v)))
      lines.fail("bad entry '" + line + "'");
    if (i < 1 || i > M.rows() || j < 1 || j > M.cols())
      lines.fail("index out of range in '" + line + "'");
    lines.check_value(v);
    M(i - 1, j - 1) += v;
    if (i != j && b.symmetry == "symmetric") M(j - 1, i - 1) += v;
    if (i != j && b.symmetry == "skew-symmetric") M(j - 1, i - 1) -= v;
  }
}

}  // namespace

Eigen::MatrixXd read_matrix_market(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::istringstream in(input_limits::read_file(path, "Matrix Market file"));
  std::string line;
  if (!std::getline(in, line)) throw InputError(file, "", "empty Matrix Market file", 1);
  input_limits::check_line(line, file, 1);
  const Banner banner = read_banner(line, file);
  DataLines lines(in, file);
  long rows = 0, cols = 0, entries = 0;
  read_sizes(lines, banner, rows, cols, entries);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(rows, cols);
  if (banner.format == "array")
    read_array(lines, M);
  else
    read_coordinates(lines, banner, entries, M);
  return M;
}

}  // namespace floquet
