#include "floquet/status.hpp"

#include <utility>

namespace floquet {

std::string to_string(Status status) {
  switch (status) {
    case Status::converged:
      return "converged";
    case Status::not_converged:
      return "not converged";
    case Status::numerical_issue:
      return "numerical issue";
  }
  return "unknown";
}

void Outcome::warn(std::string message, Status at_least) {
  warnings.push_back(std::move(message));
  if (static_cast<int>(at_least) > static_cast<int>(status)) status = at_least;
}

std::string Outcome::status_report() const {
  std::string text = to_string(status);
  if (!warnings.empty())
    text +=
        ", " + std::to_string(warnings.size()) + (warnings.size() == 1 ? " warning" : " warnings");
  return text;
}

OptionsCheck& OptionsCheck::require(bool condition, std::string_view field,
                                    std::string_view reason) {
  if (ok_ && !condition) fail(std::string(field) + ": " + std::string(reason));
  return *this;
}

void OptionsCheck::fail(std::string message) {
  ok_ = false;
  if (why_) *why_ = std::move(message);
}

}  // namespace floquet
