#include "cli_conventions.hpp"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>

#include "floquet/format.hpp"

#ifndef FLOQUET_VERSION
#error "FLOQUET_VERSION is set by tools/common/CMakeLists.txt"
#endif

namespace floquet::cli {

bool read_number(const std::string& text, double& value, std::string& why) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  value = std::strtod(begin, &end);
  if (text.empty() || end == begin || *end != '\0' || std::isnan(value)) {
    why = "'" + text + "' is not a number";
    return false;
  }
  if (std::isinf(value) || errno == ERANGE) {
    if (std::isinf(value) || std::abs(value) > 1.0) {
      why = text + " is out of range (beyond ±1.8e308)";
      return false;
    }
    errno = 0;  // underflow to a subnormal or zero is a number close enough to what was meant
  }
  return true;
}

namespace {

CLI::Validator signed_check(bool strictly_positive) {
  return CLI::Validator(
      [strictly_positive](std::string& text) -> std::string {
        double value = 0.0;
        std::string why;
        if (!read_number(text, value, why)) return why;
        if (strictly_positive ? value > 0.0 : value >= 0.0) return {};
        return text + " is out of range: must be " + (strictly_positive ? "> 0" : ">= 0");
      },
      strictly_positive ? "POSITIVE" : "NONNEGATIVE", strictly_positive ? "positive" : "nonneg");
}

const CLI::Validator any_number(
    [](std::string& text) -> std::string {
      double value = 0.0;
      std::string why;
      return read_number(text, value, why) ? std::string() : why;
    },
    "", "number");

// CLI11's type name with the validators' descriptions appended ("INT:POSITIVE"): the base type.
std::string base_type(const std::string& type_name) {
  return type_name.substr(0, type_name.find(':'));
}
bool is_numeric(const std::string& type) {
  return type == "FLOAT" || type == "NUMBER";
}
bool is_whole(const std::string& type) {
  return type == "INT" || type == "UINT";
}

void apply_to_options(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    if (option->get_type_size() == 0) continue;  // flags
    option->capture_default_str();
    const std::string shown = option->get_default_str();
    if (shown == "nan" || shown == "[]" || shown == "\"\"") option->default_str("");
    const std::string type = base_type(option->get_type_name());
    if (is_numeric(type)) option->check(any_number);
    if (is_whole(type)) option->check(whole_number_in(type == "UINT" ? 0 : INT_MIN, INT_MAX));
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    apply_to_options(*sub);
}

}  // namespace

const CLI::Validator positive_number = signed_check(true);
const CLI::Validator non_negative_number = signed_check(false);

CLI::Validator whole_number_in(long long lowest, long long highest) {
  return CLI::Validator(
      [lowest, highest](std::string& text) -> std::string {
        double value = 0.0;
        std::string why;
        if (!read_number(text, value, why)) return why;
        if (value != std::floor(value)) return text + " is not a whole number";
        if (value < static_cast<double>(lowest) || value > static_cast<double>(highest))
          return text + " is out of range: must be from " + std::to_string(lowest) + " to " +
                 std::to_string(highest);
        // CLI11 converts integers with strtoll: give it the plain digits ("1e3" → "1000").
        text = std::to_string(static_cast<long long>(value));
        return {};
      },
      "", "whole");
}

std::string version_text(const std::string& program) {
  return program + " " + FLOQUET_VERSION;
}

void apply_cli_conventions(CLI::App& app, const std::string& program) {
  app.set_version_flag("--version", version_text(program), "print the version and exit");
  apply_to_options(app);
}

}  // namespace floquet::cli
