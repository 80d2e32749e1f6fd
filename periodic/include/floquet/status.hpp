// The one status model of every computational entry point (after Eigen's ComputationInfo and
// Ceres' Solver::Summary): a result carries a Status, its warnings and a one-line brief_report();
// an options struct says whether it is valid (Ceres' Options::IsValid).
//
//   floquet::ExponentOptions options;
//   options.tolerance = -1.0;
//   std::string why;
//   if (!options.is_valid(&why)) std::puts(why.c_str());   // "tolerance: must be a finite number >
//   0"
//
//   const floquet::ExponentResult r = floquet::poincare_exponents(A);
//   if (!r.is_usable()) ...;           // numerical_issue: do not use the values
//   std::puts(r.brief_report().c_str());
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "floquet/errors.hpp"

namespace floquet {

enum class Status {
  converged,       // the result meets the requested accuracy
  not_converged,   // a result was produced but misses the requested accuracy (a cap was reached)
  numerical_issue  // the values are not trustworthy (see the warnings)
};
std::string to_string(Status status);  // "converged", "not converged", "numerical issue"

// What every result carries beside its values. Results derive from it.
struct Outcome {
  Status status = Status::converged;
  // Everything the caller should know: caps reached, fallbacks taken, checks that failed.
  std::vector<std::string> warnings;

  bool converged() const { return status == Status::converged; }
  // The values may be used (converged, or not converged but finite and meaningful).
  bool is_usable() const { return status != Status::numerical_issue; }
  // Adds a warning; the status becomes `at_least` when that is worse than the present one.
  void warn(std::string message, Status at_least = Status::converged);
  // "<status>[, N warnings]", the common tail of every brief_report().
  std::string status_report() const;
};

// Collects the first failed requirement of an options check as "field: reason" (the form
// InputError prints), for the is_valid(std::string* why) methods of the options structs.
class OptionsCheck {
 public:
  explicit OptionsCheck(std::string* why) : why_(why) {}
  OptionsCheck& require(bool condition, std::string_view field, std::string_view reason);
  // The check of nested options, their fields prefixed by `prefix` + "." when it is not empty.
  template <class Options>
  OptionsCheck& nested(const Options& options, std::string_view prefix = {}) {
    std::string inner;
    if (ok_ && !options.is_valid(&inner))
      fail(prefix.empty() ? inner : std::string(prefix) + "." + inner);
    return *this;
  }
  bool ok() const { return ok_; }

 private:
  void fail(std::string message);
  std::string* why_;
  bool ok_ = true;
};

// Throws InputError with the reason of options.is_valid() when the options are not valid.
template <class Options>
void require_valid(const Options& options) {
  std::string why;
  if (!options.is_valid(&why)) throw InputError("", "", why);
}

}  // namespace floquet
