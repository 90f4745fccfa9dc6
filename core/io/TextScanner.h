#pragma once
// Line and token scanning for the text mesh formats (OBJ, ASCII PLY, OFF, ASCII STL): no
// allocation, CRLF accepted, numbers parsed with std::from_chars (locale-independent, exact).

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace mensura::text {

inline bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

// The offset of the first byte in the first `window` bytes that no text file contains (NUL and
// other control characters except tab, line feed, vertical tab, form feed and carriage return),
// or npos. Used to refuse binary data with a clear message instead of a parse error.
inline std::size_t findBinaryByte(std::string_view text, std::size_t window = 4096) {
  const std::size_t end = std::min(text.size(), window);
  for (std::size_t i = 0; i < end; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && (c < '\t' || c > '\r')) || c == 0x7f) return i;
  }
  return std::string_view::npos;
}

// Splits text into lines; a trailing '\r' (CRLF files) is dropped. Line numbers are 1-based.
class LineScanner {
public:
  explicit LineScanner(std::string_view text, long firstLine = 1)
      : text_(text), nextLine_(firstLine) {}

  // line: out, the next line without its terminator. Returns false at the end of the text.
  bool next(std::string_view& line) {
    if (position_ >= text_.size()) return false;
    const char* begin = text_.data() + position_;
    const void* newline = std::memchr(begin, '\n', text_.size() - position_);
    const std::size_t length =
        newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - begin)
                : text_.size() - position_;
    position_ += length + (newline ? 1 : 0);
    line = std::string_view(begin, length);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lineNumber_ = nextLine_++;
    return true;
  }
  long lineNumber() const { return lineNumber_; }  // of the line last returned
  std::size_t offset() const { return position_; } // bytes consumed so far

private:
  std::string_view text_;
  std::size_t position_ = 0;
  long nextLine_;
  long lineNumber_ = 0;
};

// Removes and returns the next blank-separated token of `rest` (empty when none is left).
inline std::string_view nextToken(std::string_view& rest) {
  std::size_t i = 0;
  while (i < rest.size() && isBlank(rest[i]))
    ++i;
  std::size_t j = i;
  while (j < rest.size() && !isBlank(rest[j]))
    ++j;
  const std::string_view token = rest.substr(i, j - i);
  rest.remove_prefix(j);
  return token;
}

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && isBlank(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back()))
    s.remove_suffix(1);
  return s;
}

// The whole token as a number; false if it is not one (or has trailing characters).
inline bool parseNumber(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  return error == std::errc() && end == token.data() + token.size();
}
inline bool parseNumber(std::string_view token, std::int64_t& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  return error == std::errc() && end == token.data() + token.size();
}

// Quotes a token for an error message, shortened and with unprintable bytes escaped.
inline std::string quoted(std::string_view token) {
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < 40; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      static constexpr char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if (token.size() > 40) out += "...";
  return out + "'";
}

} // namespace mensura::text
