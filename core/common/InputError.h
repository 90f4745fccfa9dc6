#pragma once
// The one error type for bad input: it names the source (a file path or "M.json"), the place in
// it where known, and the reason, and formats them as one line for the CLI and the GUI's dialogs.

#include <optional>
#include <stdexcept>
#include <string>

namespace mensura {

class InputError : public std::runtime_error {
public:
  // source:  in, the file path (or another name the user knows the input by)
  // reason:  in, what is wrong, in words a user understands ("face 12 refers to vertex 99 of 40")
  // line:    in, 1-based line number in a text file, where known
  InputError(std::string source, std::string reason, std::optional<long> line = std::nullopt);

  const std::string& source() const { return source_; }
  const std::string& reason() const { return reason_; }
  std::optional<long> line() const { return line_; }

private:
  std::string source_;
  std::string reason_;
  std::optional<long> line_;
};

} // namespace mensura
