#include "core/common/InputError.h"

namespace mensura {
namespace {
std::string formatMessage(const std::string& source, const std::string& reason,
                          std::optional<long> line) {
  std::string message = source;
  if (line) message += ":" + std::to_string(*line);
  return message + ": " + reason;
}
} // namespace

InputError::InputError(std::string source, std::string reason, std::optional<long> line)
    : std::runtime_error(formatMessage(source, reason, line)), source_(std::move(source)),
      reason_(std::move(reason)), line_(line) {}

} // namespace mensura
