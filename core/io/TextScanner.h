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

// True when the text's first line break is a lone carriage return (the line endings of classic
// Mac OS), which the line scanner would not split: the whole file would read as one line.
inline bool endsLinesWithCarriageReturns(std::string_view text) {
  const std::size_t at = text.find_first_of("\r\n");
  return at != std::string_view::npos && text[at] == '\r' &&
         (at + 1 == text.size() || text[at + 1] != '\n');
}

// The message for such a text.
inline const char* carriageReturnMessage() {
  return "ends its lines with a carriage return alone (classic Mac OS); Mensura reads LF or "
         "CRLF line endings: convert the file, e.g. with tr '\\r' '\\n'";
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
// Plain decimals of up to 15 significant digits ("-0.3492", "1700.25") take a fast path that
// is still correctly rounded (an exact integer divided by an exact power of ten, one IEEE
// rounding: Clinger's fast path); everything else goes to std::from_chars.
inline bool parseNumber(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const char* p = token.data();
  const char* const end = p + token.size();
  if (token.size() > 17) { // more than a sign, 15 digits and a point: not for the fast path
    const auto [stop, error] = std::from_chars(p, end, value);
    return error == std::errc() && stop == end;
  }
  const bool negative = *p == '-';
  const char* q = p + (negative ? 1 : 0);
  std::uint64_t digits = 0;
  int significant = 0, decimals = 0;
  bool point = false, any = false;
  for (; q != end; ++q) {
    if (*q >= '0' && *q <= '9') {
      digits = digits * 10 + static_cast<std::uint64_t>(*q - '0');
      any = true;
      if (digits != 0) ++significant;
      if (point) ++decimals;
    } else if (*q == '.' && !point) {
      point = true;
    } else {
      break;
    }
  }
  if (q == end && any && significant <= 15) {
    static constexpr double powers[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
    if (decimals <= 15) {
      const double magnitude = static_cast<double>(digits) / powers[decimals];
      value = negative ? -magnitude : magnitude;
      return true;
    }
  }
  const auto [stop, error] = std::from_chars(p, end, value);
  return error == std::errc() && stop == end;
}

// Parses a decimal integer at p (optional '-'), advancing p past it; false if there is none
// or it does not fit in 64 bits. Faster than std::from_chars for the many indices of a mesh.
inline bool parseInteger(const char*& p, const char* end, std::int64_t& value) {
  const bool negative = p != end && *p == '-';
  const char* q = p + (negative ? 1 : 0);
  const char* const first = q;
  std::uint64_t magnitude = 0;
  for (; q != end && *q >= '0' && *q <= '9'; ++q) {
    if (magnitude > (std::uint64_t{1} << 62)) return false; // far beyond any index or count
    magnitude = magnitude * 10 + static_cast<std::uint64_t>(*q - '0');
  }
  if (q == first) return false;
  value = negative ? -static_cast<std::int64_t>(magnitude) : static_cast<std::int64_t>(magnitude);
  p = q;
  return true;
}
inline bool parseNumber(std::string_view token, std::int64_t& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const char* p = token.data();
  const char* const end = p + token.size();
  return parseInteger(p, end, value) && p == end;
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
