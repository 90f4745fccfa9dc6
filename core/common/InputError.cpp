#include "core/common/InputError.h"

namespace mensura {
namespace {
std::string formatMessage(const std::string& source, const std::string& reason,
                          std::optional<long> line) {
  // Appended piece by piece: ":" + std::to_string(...) makes GCC 12 warn falsely (-Wrestrict,
  // bug 105329) in a clean Release build.
  std::string message = source;
  if (line) {
    message += ':';
    message += std::to_string(*line);
  }
  message += ": ";
  message += reason;
  return message;
}
} // namespace

InputError::InputError(std::string source, std::string reason, std::optional<long> line)
    : std::runtime_error(formatMessage(source, reason, line)), source_(std::move(source)),
      reason_(std::move(reason)), line_(line) {}

} // namespace mensura
