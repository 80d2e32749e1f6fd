// Internal (CMake target floquet_yaml, not installed): how every reader of the project reads a
// plain YAML/JSON number, in one place, so that the YAML reader, the model reader's test for
// numeric entries and the packed-matrix fast path cannot disagree on what a number is.
//
//   const PlainNumber n = read_plain_number("+2.5e-1");  // n.ok(), n.value == 0.25
#pragma once

#include <charconv>
#include <string_view>
#include <system_error>

namespace floquet::detail {

struct PlainNumber {
  double value = 0.0;
  std::errc error = std::errc();  // std::from_chars's: result_out_of_range, invalid_argument
  bool whole = false;             // the number took the whole text

  bool ok() const { return error == std::errc() && whole; }
};

// An optional leading '+', then std::from_chars over the rest (infinities and NaN spelled as
// from_chars spells them parse; the callers decide about them).
inline PlainNumber read_plain_number(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  PlainNumber out;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), out.value);
  out.error = error;
  out.whole = end == text.data() + text.size();
  return out;
}

// YAML's spellings of infinity and NaN (.inf, -.Inf, .NAN, …), after an optional leading '+':
// numbers to YAML, which the readers refuse as not finite.
inline bool is_yaml_special_float(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  for (std::string_view special :
       {".inf", ".Inf", ".INF", "-.inf", "-.Inf", "-.INF", ".nan", ".NaN", ".NAN"})
    if (text == special) return true;
  return false;
}

}  // namespace floquet::detail
