// load_reference (maneuvers.hpp): a user's desired motion from CSV.
#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "aqua/maneuvers.hpp"
#include "aqua/vehicle_state.hpp"
#include "floquet/constants.hpp"
#include "floquet/errors.hpp"
#include "floquet/format.hpp"
#include "floquet/input_limits.hpp"
#include "reference_table.hpp"

namespace aqua {
namespace {

// The columns a reference may have, in Reference order: velocities, then positions.
constexpr std::array<const char*, 12> known_columns = {
    "u_d", "v_d", "w_d", "p_d", "q_d", "r_d", "x_d", "y_d", "z_d", "phi_d", "theta_d", "psi_d"};

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ','))
    fields.push_back(trimmed(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

// The parsed file: the column of each entry (-1 absent; 0 is t), and the rows.
struct ReferenceCsv {
  std::string file;
  std::array<int, 12> column;  // of u_d … psi_d in the rows
  std::vector<std::vector<double>> rows;
  std::vector<double> t;  // rows[·][0]
};

std::array<int, 12> header_columns(const std::vector<std::string>& names, const std::string& file,
                                   int line) {
  std::array<int, 12> column;
  column.fill(-1);
  if (names.empty() || names[0] != "t")
    throw floquet::InputError(file, "t", "the first column must be t (s)", line);
  for (std::size_t c = 1; c < names.size(); ++c) {
    const auto known = std::find(known_columns.begin(), known_columns.end(), names[c]);
    if (known == known_columns.end())
      throw floquet::InputError(file, names[c].empty() ? "(empty)" : names[c],
                                "unknown column (known: t, u_d, v_d, w_d, p_d, q_d, r_d, x_d, "
                                "y_d, z_d, phi_d, theta_d, psi_d)",
                                line);
    int& slot = column[known - known_columns.begin()];
    if (slot >= 0) throw floquet::InputError(file, names[c], "column given twice", line);
    slot = static_cast<int>(c);
  }
  return column;
}

double parse_number(const std::string& text, const ReferenceCsv& csv, const std::string& name,
                    int line) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
    throw floquet::InputError(csv.file, name, "not a number: '" + text + "'", line);
  if (!std::isfinite(v)) throw floquet::InputError(csv.file, name, "not finite: " + text, line);
  return v;
}

void parse_row(const std::string& text, int line, const std::vector<std::string>& names,
               ReferenceCsv& csv) {
  const std::vector<std::string> fields = split_fields(text);
  if (fields.size() != names.size())
    throw floquet::InputError(csv.file,
                              fields.size() < names.size()
                                  ? names[fields.size()]
                                  : "column " + std::to_string(names.size() + 1),
                              "expected " + std::to_string(names.size()) + " values, got " +
                                  std::to_string(fields.size()),
                              line);
  std::vector<double> row;
  for (std::size_t c = 0; c < fields.size(); ++c)
    row.push_back(parse_number(fields[c], csv, names[c], line));
  if (csv.t.empty() && row[0] != 0.0)
    throw floquet::InputError(csv.file, "t", "the first row must be at t = 0", line);
  if (!csv.t.empty() && !(row[0] > csv.t.back()))
    throw floquet::InputError(csv.file, "t", "must increase from row to row", line);
  if (csv.column[10] >= 0 && std::abs(row[csv.column[10]]) >= 0.5 * floquet::pi - 1e-6)
    throw floquet::InputError(csv.file, "theta_d", "pitch at +-90 degrees (gimbal lock)", line);
  csv.t.push_back(row[0]);
  csv.rows.push_back(std::move(row));
}

ReferenceCsv read_csv(const std::filesystem::path& path) {
  ReferenceCsv csv;
  csv.file = path.string();
  std::istringstream in(floquet::input_limits::read_file(path, "reference file"));
  std::string text;
  std::vector<std::string> names;
  for (int line = 1; std::getline(in, text); ++line) {
    floquet::input_limits::check_line(text, csv.file, line);
    text = trimmed(text);
    if (text.empty() || text[0] == '#') continue;
    if (names.empty()) {
      names = split_fields(text);
      csv.column = header_columns(names, csv.file, line);
    } else {
      if (csv.rows.size() >= floquet::input_limits::table_rows)
        throw floquet::InputError(
            csv.file, "",
            "rows exceed the limit of " + std::to_string(floquet::input_limits::table_rows), line);
      parse_row(text, line, names, csv);
    }
  }
  if (names.empty()) throw floquet::InputError(csv.file, "t", "no header row");
  if (csv.rows.size() < 2)
    throw floquet::InputError(csv.file, "t", "needs at least two rows (t = 0 and a later time)");
  return csv;
}

// Entry `entry` (0…11 as known_columns) at t: linear between rows, held after the last.
double interpolated(const ReferenceCsv& csv, int entry, double t) {
  const int c = csv.column[entry];
  if (c < 0) return 0.0;
  const auto upper = std::upper_bound(csv.t.begin(), csv.t.end(), t);
  if (upper == csv.t.begin()) return csv.rows.front()[c];
  if (upper == csv.t.end()) return csv.rows.back()[c];
  const std::size_t k = static_cast<std::size_t>(upper - csv.t.begin()) - 1;
  const double w = (t - csv.t[k]) / (csv.t[k + 1] - csv.t[k]);
  return (1.0 - w) * csv.rows[k][c] + w * csv.rows[k + 1][c];
}

// The slope of entry `entry` in the segment holding t.
double slope(const ReferenceCsv& csv, int entry, double t) {
  const int c = csv.column[entry];
  if (c < 0) return 0.0;
  const auto upper = std::upper_bound(csv.t.begin(), csv.t.end(), t);
  if (upper == csv.t.begin() || upper == csv.t.end()) return 0.0;
  const std::size_t k = static_cast<std::size_t>(upper - csv.t.begin()) - 1;
  return (csv.rows[k + 1][c] - csv.rows[k][c]) / (csv.t[k + 1] - csv.t[k]);
}

detail::ReferenceDefinition csv_definition(std::shared_ptr<const ReferenceCsv> csv) {
  detail::ReferenceDefinition d;
  d.duration = csv->t.back();
  const auto entries = [csv](int first, auto value) {
    return [csv, first, value](double t) {
      Vector6 v;
      for (int i = 0; i < 6; ++i)
        v[i] = value(*csv, first + i, t);
      return v;
    };
  };
  d.velocity = entries(0, interpolated);
  d.acceleration = entries(0, slope);
  d.position = entries(6, interpolated);
  for (int i = 0; i < 6; ++i)
    d.prescribed[i] = csv->column[6 + i] >= 0;
  return d;
}

}  // namespace

Maneuver load_reference(const std::filesystem::path& path) {
  const auto csv = std::make_shared<const ReferenceCsv>(read_csv(path));
  Maneuver m;
  m.name = path.filename().string();
  m.description = "reference from " + path.string() + " (" + std::to_string(csv->rows.size()) +
                  " rows, " + floquet::format_number(csv->t.back(), 6) + " s)";
  m.duration = csv->t.back();
  try {
    m.reference = detail::tabulate_reference(csv_definition(csv));
  } catch (const floquet::NumericalError& e) {
    throw floquet::InputError(
        path.string(), "theta_d",
        "the integrated attitude reaches pitch +-90 degrees: " + std::string(e.what()));
  }
  const Reference start = m.reference(0.0);
  m.initial.eta = start.position;
  m.initial.nu = start.velocity;
  m.tracked = state_index::u;
  return m;
}

}  // namespace aqua
