#include "placement_arguments.hpp"

#include <cctype>
#include <exception>
#include <regex>
#include <sstream>

#include "cli_conventions.hpp"
#include "floquet/errors.hpp"

namespace floquet::cli {
namespace {

// One number of an --exponents entry (already matched by the pattern, so only the range can fail).
double exponent_part(const std::string& text) {
  double value = 0.0;
  std::string why;
  if (!read_number(text, value, why)) throw InputError("", "--exponents", why);
  return value;
}

}  // namespace

// "-1, -2, -0.5+0.3i, -0.5-0.3i" → complex numbers; "3i" and "-2.5" are accepted.
std::vector<std::complex<double>> parse_exponents(const std::string& list) {
  static const std::regex number(
      R"(^\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)?\s*(?:([+-])\s*((?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)?\s*i)?\s*$)");
  static const std::regex pure_imaginary(
      R"(^\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)?\s*i\s*$)");
  std::vector<std::complex<double>> values;
  std::stringstream in(list);
  std::string token;
  while (std::getline(in, token, ',')) {
    std::smatch m;
    if (std::regex_match(token, m, pure_imaginary)) {
      const std::string b = m[1].str();
      values.emplace_back(0.0, b.empty() || b == "+" ? 1.0 : (b == "-" ? -1.0 : exponent_part(b)));
    } else if (std::regex_match(token, m, number) && (m[1].matched || m[2].matched)) {
      const double re = m[1].matched ? exponent_part(m[1].str()) : 0.0;
      double im = 0.0;
      if (m[2].matched)
        im = (m[2].str() == "-" ? -1.0 : 1.0) * (m[3].matched ? exponent_part(m[3].str()) : 1.0);
      values.emplace_back(re, im);
    } else {
      throw InputError("", "--exponents",
                       "cannot read '" + token + "' as a real or complex number (like -0.5+0.3i)");
    }
  }
  if (values.empty()) throw InputError("", "--exponents", "no exponents given");
  return values;
}

int parse_phases(const std::string& text, const std::string& option) {
  if (text == "auto") return 0;
  std::size_t used = 0;
  long value = 0;
  try {
    value = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || value < 1 || value > (1L << 24))
    throw InputError("", option,
                     "'" + text + "' is neither 'auto' nor a phase count from 1 to 16777216");
  return static_cast<int>(value);
}

std::vector<int> parse_modes(const std::string& list) {
  std::vector<int> modes;
  if (list.empty()) return modes;
  std::stringstream in(list);
  std::string token;
  while (std::getline(in, token, ',')) {
    std::size_t used = 0;
    int value = 0;
    try {
      value = std::stoi(token, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < token.size() && std::isspace(static_cast<unsigned char>(token[used])))
      ++used;
    if (used != token.size() || token.empty())
      throw InputError("", "--modes", "cannot read '" + token + "' as a mode index");
    modes.push_back(value);
  }
  return modes;
}

}  // namespace floquet::cli
