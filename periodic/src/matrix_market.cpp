#include "floquet/matrix_market.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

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

// The data of a file for the sparse reader: one pass over the text with std::from_chars.
class FastLines {
 public:
  FastLines(const std::string& text, std::size_t start, std::string file, int line)
      : text_(text), position_(start), file_(std::move(file)), line_number_(line) {}
  // The next data line (comments and blank lines skipped) as [begin, end); false at the end.
  bool next(const char*& begin, const char*& end) {
    while (position_ < text_.size()) {
      const std::size_t stop = std::min(text_.find('\n', position_), text_.size());
      begin = text_.data() + position_;
      end = text_.data() + stop;
      position_ = stop + 1;
      ++line_number_;
      if (static_cast<std::size_t>(end - begin) > input_limits::line_chars)
        input_limits::check_line(std::string(begin, end), file_, line_number_);
      while (begin < end && (*begin == ' ' || *begin == '\t'))
        ++begin;
      while (end > begin && (end[-1] == '\r' || end[-1] == ' ' || end[-1] == '\t'))
        --end;
      if (begin == end || *begin == '%') continue;
      return true;
    }
    return false;
  }
  [[noreturn]] void fail(const std::string& reason) const {
    throw InputError(file_, "", reason, line_number_);
  }

 private:
  const std::string& text_;
  std::size_t position_;
  std::string file_;
  int line_number_;
};

// Reads a number at p (skipping blanks); false when there is none.
template <class T>
bool read_number(const char*& p, const char* end, T& value) {
  while (p < end && (*p == ' ' || *p == '\t'))
    ++p;
  if (p < end && *p == '+') {
    ++p;
    if (p < end && (*p == '-' || *p == '+')) return false;  // "+-5"
  }
  const auto [stop, ec] = std::from_chars(p, end, value);
  if (ec != std::errc() || (stop < end && *stop != ' ' && *stop != '\t')) return false;
  p = stop;
  return true;
}

void read_sparse_sizes(FastLines& lines, const Banner& b, long& rows, long& cols, long& entries) {
  const char *begin = nullptr, *end = nullptr;
  if (!lines.next(begin, end)) lines.fail("missing size line");
  const std::string line(begin, end);
  const char* p = begin;
  const bool ok = read_number(p, end, rows) && read_number(p, end, cols) &&
                  (b.format == "array" || read_number(p, end, entries));
  if (!ok || rows <= 0 || cols <= 0 || entries < 0) lines.fail("bad size line '" + line + "'");
  if (rows > input_limits::sparse_dimension || cols > input_limits::sparse_dimension)
    lines.fail("a " + std::to_string(rows) + "x" + std::to_string(cols) +
               " matrix exceeds the limit of " + std::to_string(input_limits::sparse_dimension) +
               " rows and columns");
  if (b.format == "array") entries = rows * cols;  // both at most 1e7: no overflow
  if (static_cast<double>(entries) > input_limits::sparse_entries)
    lines.fail(std::to_string(entries) + " entries exceed the limit of " +
               std::to_string(static_cast<long>(input_limits::sparse_entries)));
  if (b.symmetry != "general" && rows != cols) lines.fail("a symmetric matrix must be square");
}

using Triplets = std::vector<Eigen::Triplet<double, int>>;

void read_sparse_entries(FastLines& lines, const Banner& b, long rows, long cols, long entries,
                         Triplets& triplets) {
  const char *begin = nullptr, *end = nullptr;
  for (long k = 0; k < entries; ++k) {
    if (!lines.next(begin, end)) lines.fail("fewer entries than declared");
    const char* p = begin;
    long i = k % rows + 1, j = k / rows + 1;  // the array format's column-major order
    double v = 1.0;
    const bool ok = (b.format == "array" || (read_number(p, end, i) && read_number(p, end, j))) &&
                    (b.field == "pattern" || read_number(p, end, v));
    while (p < end && (*p == ' ' || *p == '\t'))
      ++p;
    if (!ok || p != end) lines.fail("bad entry '" + std::string(begin, end) + "'");
    if (i < 1 || i > rows || j < 1 || j > cols)
      lines.fail("index out of range in '" + std::string(begin, end) + "'");
    if (!std::isfinite(v)) lines.fail("non-finite entry");
    if (v == 0.0 && b.format == "array") continue;
    triplets.emplace_back(static_cast<int>(i - 1), static_cast<int>(j - 1), v);
    if (i != j && b.symmetry == "symmetric")
      triplets.emplace_back(static_cast<int>(j - 1), static_cast<int>(i - 1), v);
    if (i != j && b.symmetry == "skew-symmetric")
      triplets.emplace_back(static_cast<int>(j - 1), static_cast<int>(i - 1), -v);
  }
}

}  // namespace

Eigen::SparseMatrix<double, Eigen::RowMajor> read_sparse_matrix_market(
    const std::filesystem::path& path) {
  const std::string file = path.string();
  const std::string text =
      input_limits::read_file(path, "Matrix Market file", input_limits::sparse_file_bytes);
  const std::size_t first_end = std::min(text.find('\n'), text.size());
  if (text.empty()) throw InputError(file, "", "empty Matrix Market file", 1);
  const std::string banner_line = text.substr(0, first_end);
  input_limits::check_line(banner_line, file, 1);
  const Banner banner = read_banner(banner_line, file);
  FastLines lines(text, first_end + 1, file, 1);
  long rows = 0, cols = 0, entries = 0;
  read_sparse_sizes(lines, banner, rows, cols, entries);
  Triplets triplets;
  // Reserved from what the text can hold (an entry is at least "i j\n"), not from the declared
  // count, which three lines could set to the limit.
  const auto possible = std::min<std::size_t>(static_cast<std::size_t>(entries), text.size() / 4);
  triplets.reserve(possible * (banner.symmetry == "general" ? 1 : 2));
  read_sparse_entries(lines, banner, rows, cols, entries, triplets);
  Eigen::SparseMatrix<double, Eigen::RowMajor> M(rows, cols);
  M.setFromTriplets(triplets.begin(), triplets.end());
  M.makeCompressed();
  return M;
}

long matrix_market_rows(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(file, "", "not a regular file (a Matrix Market file must be one)");
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line)) throw InputError(file, "", "empty Matrix Market file", 1);
  input_limits::check_line(line, file, 1);
  const Banner banner = read_banner(line, file);
  for (int number = 2; number <= 1000 && std::getline(in, line); ++number) {
    input_limits::check_line(line, file, number);
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '%') continue;
    std::istringstream sizes(line);
    long rows = 0, cols = 0;
    if (!(sizes >> rows >> cols) || rows <= 0 || cols <= 0)
      throw InputError(file, "", "bad size line '" + line + "'", number);
    return rows;
  }
  throw InputError(file, "", "missing size line");
}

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
