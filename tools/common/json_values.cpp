#include "json_values.hpp"

#include <cmath>
#include <cstdio>

namespace floquet::cli {

void write_matrix(JsonWriter& w, const Eigen::MatrixXd& M) {
  w.begin_array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    const Eigen::RowVectorXd row = M.row(i);
    w.inline_array(row.data(), static_cast<std::size_t>(row.size()));
  }
  w.end_array();
}

void write_complex_list(JsonWriter& w, const Eigen::VectorXcd& values) {
  w.begin_array();
  for (Eigen::Index i = 0; i < values.size(); ++i)
    w.value(values[i]);
  w.end_array();
}

void write_real_list(JsonWriter& w, const Eigen::VectorXd& values) {
  w.begin_array();
  for (Eigen::Index i = 0; i < values.size(); ++i)
    w.value(values[i]);
  w.end_array();
}

void write_flag_list(JsonWriter& w, const std::vector<bool>& values) {
  w.begin_array();
  for (bool v : values)
    w.value(v);
  w.end_array();
}

std::string complex_text(std::complex<double> z, int digits) {
  char buffer[96];
  if (z.imag() == 0.0)
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, z.real());
  else
    std::snprintf(buffer, sizeof buffer, "%.*g %c %.*gi", digits, z.real(),
                  z.imag() < 0 ? '-' : '+', digits, std::abs(z.imag()));
  return buffer;
}

void write_harmonic_terms(JsonWriter& w, const PeriodicMatrix& series) {
  w.key("constant");
  write_matrix(w, series.constant_term());
  w.key("harmonics").begin_array();
  for (const Harmonic& h : series.harmonics()) {
    w.begin_object();
    w.key("order").value(h.order);
    w.key("cos");
    write_matrix(w, h.cos);
    w.key("sin");
    write_matrix(w, h.sin);
    w.end_object();
  }
  w.end_array();
}

void write_string_list(JsonWriter& w, const std::vector<std::string>& values) {
  w.begin_array();
  for (const std::string& value : values)
    w.value(value);
  w.end_array();
}

}  // namespace floquet::cli
