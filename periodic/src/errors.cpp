#include "floquet/errors.hpp"

#include <utility>

namespace floquet {
namespace {

std::string compose(const std::string& file, const std::string& field, const std::string& reason,
                    int line) {
  // Built with append(): GCC 12 reports a false -Wrestrict on chained operator+ here.
  std::string message;
  if (!file.empty()) {
    message.append(file);
    if (line > 0) message.append(":").append(std::to_string(line));
    message.append(": ");
  }
  if (!field.empty()) message.append(field).append(": ");
  message.append(reason);
  return message;
}

}  // namespace

InputError::InputError(std::string file, std::string field, std::string reason, int line)
    : Error(compose(file, field, reason, line)),
      file_(std::move(file)),
      field_(std::move(field)),
      reason_(std::move(reason)),
      line_(line) {}

}  // namespace floquet
