// A minimal JSON writer for the CLI's machine-readable output (numbers in round-trip form,
// non-finite numbers as null).
#pragma once

#include <complex>
#include <string>
#include <vector>

namespace floquet::cli {

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(const std::string& name);
  JsonWriter& value(double x);
  JsonWriter& value(long long x);
  JsonWriter& value(int x) { return value(static_cast<long long>(x)); }
  JsonWriter& value(bool b);
  JsonWriter& value(const std::string& s);
  JsonWriter& value(const char* s) { return value(std::string(s)); }
  JsonWriter& value(std::complex<double> z);  // [re, im]
  // A list of numbers on one line: [a, b, c].
  JsonWriter& inline_array(const double* values, std::size_t count);
  const std::string& str() const { return out_; }

 private:
  void separate();
  void newline();
  void string_literal(const std::string& s);
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
  int depth() const { return static_cast<int>(first_.size()); }
};

}  // namespace floquet::cli
