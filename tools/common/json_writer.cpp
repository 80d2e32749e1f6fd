#include "json_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace floquet::cli {

void JsonWriter::newline() {
  out_ += '\n';
  out_.append(static_cast<std::size_t>(2 * depth()), ' ');
}

void JsonWriter::separate() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) out_ += ",";
    first_.back() = false;
    newline();
  }
}

JsonWriter& JsonWriter::begin_object() {
  separate();
  out_ += "{";
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::end_object() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) newline();
  out_ += "}";
  return *this;
}

JsonWriter& JsonWriter::begin_array() {
  separate();
  out_ += "[";
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::end_array() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) newline();
  out_ += "]";
  return *this;
}

JsonWriter& JsonWriter::key(const std::string& name) {
  separate();
  string_literal(name);
  out_ += ": ";
  after_key_ = true;
  return *this;
}

JsonWriter& JsonWriter::value(double x) {
  separate();
  if (!std::isfinite(x)) {
    out_ += "null";
    return *this;
  }
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  out_.append(buffer, ec == std::errc() ? end : buffer);
  return *this;
}

JsonWriter& JsonWriter::value(long long x) {
  separate();
  out_ += std::to_string(x);
  return *this;
}

JsonWriter& JsonWriter::value(bool b) {
  separate();
  out_ += b ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::value(const std::string& s) {
  separate();
  string_literal(s);
  return *this;
}

void JsonWriter::string_literal(const std::string& s) {
  out_ += '"';
  for (unsigned char c : s) {
    if (c == '"')
      out_ += "\\\"";
    else if (c == '\\')
      out_ += "\\\\";
    else if (c == '\n')
      out_ += "\\n";
    else if (c < 0x20) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\u%04x", c);
      out_ += hex;
    } else {
      out_ += static_cast<char>(c);
    }
  }
  out_ += '"';
}

JsonWriter& JsonWriter::inline_array(const double* values, std::size_t count) {
  separate();
  out_ += '[';
  for (std::size_t i = 0; i < count; ++i) {
    if (i) out_ += ", ";
    JsonWriter number;
    number.value(values[i]);
    out_ += number.str();
  }
  out_ += ']';
  return *this;
}

JsonWriter& JsonWriter::value(std::complex<double> z) {
  separate();
  // Inline pair: [re, im].
  JsonWriter inner;
  std::string re = (inner.value(z.real()), inner.str());
  JsonWriter inner2;
  std::string im = (inner2.value(z.imag()), inner2.str());
  out_ += "[" + re + ", " + im + "]";
  return *this;
}

}  // namespace floquet::cli
