#include "core/io/Json.h"

#include "core/common/InputError.h"
#include "core/io/AtomicFile.h"
#include "core/io/FileBytes.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <stdexcept>
#include <system_error>

namespace mensura {

// ---------------------------------------------------------------------------------------------
// JsonValue

JsonValue::JsonValue(Object o) : data_(std::move(o)) {}

JsonValue JsonValue::array(std::initializer_list<JsonValue> elements) {
  return JsonValue(Array(elements));
}

JsonValue JsonValue::object() {
  return JsonValue(Object{});
}

namespace {
[[noreturn]] void wrongType(JsonValue::Type actual, const char* wanted) {
  throw std::logic_error(std::string("JSON value is ") + toString(actual) + ", not " + wanted);
}
} // namespace

bool JsonValue::asBool() const {
  if (!isBool()) wrongType(type(), "a boolean");
  return std::get<bool>(data_);
}
double JsonValue::asNumber() const {
  if (!isNumber()) wrongType(type(), "a number");
  return std::get<double>(data_);
}
const std::string& JsonValue::asString() const {
  if (!isString()) wrongType(type(), "a string");
  return std::get<std::string>(data_);
}
const JsonValue::Array& JsonValue::asArray() const {
  if (!isArray()) wrongType(type(), "an array");
  return std::get<Array>(data_);
}
JsonValue::Array& JsonValue::asArray() {
  if (!isArray()) wrongType(type(), "an array");
  return std::get<Array>(data_);
}
const JsonValue::Object& JsonValue::asObject() const {
  if (!isObject()) wrongType(type(), "an object");
  return std::get<Object>(data_);
}

const JsonValue* JsonValue::find(std::string_view key) const {
  for (const JsonMember& m : asObject())
    if (m.key == key) return &m.value;
  return nullptr;
}

JsonValue& JsonValue::set(std::string key, JsonValue value) {
  if (isNull()) data_ = Object{};
  if (!isObject()) wrongType(type(), "an object");
  Object& members = std::get<Object>(data_);
  for (JsonMember& m : members)
    if (m.key == key) return m.value = std::move(value);
  members.push_back({std::move(key), std::move(value)});
  return members.back().value;
}

JsonValue& JsonValue::push(JsonValue value) {
  if (isNull()) data_ = Array{};
  Array& elements = asArray();
  elements.push_back(std::move(value));
  return elements.back();
}

std::size_t JsonValue::size() const {
  if (isArray()) return std::get<Array>(data_).size();
  if (isObject()) return std::get<Object>(data_).size();
  wrongType(type(), "an array or an object");
}

bool operator==(const JsonValue& a, const JsonValue& b) {
  return a.data_ == b.data_;
}

const char* toString(JsonValue::Type type) {
  switch (type) {
  case JsonValue::Type::Null:
    return "null";
  case JsonValue::Type::Bool:
    return "a boolean";
  case JsonValue::Type::Number:
    return "a number";
  case JsonValue::Type::String:
    return "a string";
  case JsonValue::Type::Array:
    return "an array";
  case JsonValue::Type::Object:
    return "an object";
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------
// Parser: recursive descent over the text, tracking the line for values and errors.

class JsonParser {
public:
  JsonParser(std::string_view text, const std::string& source, const Limits& limits)
      : text_(text), source_(source), limits_(limits) {}

  JsonValue parseDocument() {
    if (text_.size() > limits_.maxJsonBytes)
      throw InputError(source_, "too large: " + std::to_string(text_.size()) + " bytes, limit " +
                                    std::to_string(limits_.maxJsonBytes) + " for a JSON file");
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
    skipWhitespace();
    if (atEnd()) fail("is empty, expected a JSON value");
    JsonValue value = parseValue(0);
    skipWhitespace();
    if (!atEnd()) fail("has unexpected " + describeHere() + " after the JSON value");
    return value;
  }

private:
  [[noreturn]] void fail(const std::string& reason) const {
    throw InputError(source_, reason + columnNote(), line_);
  }
  std::string columnNote() const {
    const std::size_t lineStart = text_.rfind('\n', pos_ == 0 ? 0 : pos_ - 1);
    const std::size_t column =
        lineStart == std::string_view::npos || pos_ == 0 ? pos_ + 1 : pos_ - lineStart;
    return " (column " + std::to_string(column) + ")";
  }
  std::string describeHere() const {
    if (atEnd()) return "end of file";
    const unsigned char c = static_cast<unsigned char>(text_[pos_]);
    if (c >= 0x20 && c < 0x7f) return std::string("'") + static_cast<char>(c) + "'";
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", c);
    return std::string("byte ") + hex;
  }

  bool atEnd() const { return pos_ >= text_.size(); }
  char peek() const { return text_[pos_]; }

  void skipWhitespace() {
    while (!atEnd()) {
      const char c = peek();
      if (c == '\n')
        ++line_;
      else if (c != ' ' && c != '\t' && c != '\r')
        return;
      ++pos_;
    }
  }

  void expect(char c, const char* context) {
    skipWhitespace();
    if (atEnd() || peek() != c)
      fail(std::string("expected '") + c + "' " + context + ", found " + describeHere());
    ++pos_;
  }

  JsonValue parseValue(std::size_t depth) {
    skipWhitespace();
    if (atEnd()) fail("ended early, expected a value");
    if (++valueCount_ > limits_.maxJsonValues)
      fail("has more than " + std::to_string(limits_.maxJsonValues) +
           " values, the limit for a JSON file");
    const long line = line_;
    JsonValue value;
    switch (peek()) {
    case '{':
      value = parseObject(depth + 1);
      break;
    case '[':
      value = parseArray(depth + 1);
      break;
    case '"':
      value = JsonValue(parseString());
      break;
    case 't':
      parseWord("true"), value = JsonValue(true);
      break;
    case 'f':
      parseWord("false"), value = JsonValue(false);
      break;
    case 'n':
      parseWord("null");
      break;
    default:
      if (peek() == '-' || (peek() >= '0' && peek() <= '9'))
        value = JsonValue(parseNumber());
      else
        fail("expected a value, found " + describeHere());
    }
    value.line_ = line;
    return value;
  }

  void checkDepth(std::size_t depth) const {
    if (depth > limits_.maxJsonDepth)
      fail("nests arrays and objects deeper than the limit of " +
           std::to_string(limits_.maxJsonDepth) + " levels");
  }

  JsonValue parseObject(std::size_t depth) {
    checkDepth(depth);
    ++pos_; // '{'
    JsonValue::Object members;
    std::vector<long> keyLines;
    skipWhitespace();
    if (!atEnd() && peek() == '}') {
      ++pos_;
      return JsonValue(std::move(members));
    }
    for (;;) {
      skipWhitespace();
      if (atEnd() || peek() != '"')
        fail("expected a member name in double quotes, found " + describeHere());
      keyLines.push_back(line_);
      std::string key = parseString();
      expect(':', "after a member name");
      JsonValue value = parseValue(depth);
      members.push_back({std::move(key), std::move(value)});
      skipWhitespace();
      if (atEnd()) fail("ended inside an object, expected ',' or '}'");
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      if (peek() == '}') {
        ++pos_;
        break;
      }
      fail("expected ',' or '}' after an object member, found " + describeHere());
    }
    checkDuplicateKeys(members, keyLines);
    return JsonValue(std::move(members));
  }

  // Reports the first key (in text order) that repeats an earlier one.
  void checkDuplicateKeys(const JsonValue::Object& members, const std::vector<long>& keyLines) {
    if (members.size() < 2) return;
    std::vector<std::size_t> order(members.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return members[a].key < members[b].key; });
    std::size_t firstDuplicate = members.size();
    for (std::size_t i = 1; i < order.size(); ++i)
      if (members[order[i]].key == members[order[i - 1]].key)
        firstDuplicate = std::min(firstDuplicate, order[i]);
    if (firstDuplicate == members.size()) return;
    throw InputError(source_, "duplicate key \"" + members[firstDuplicate].key + "\"",
                     keyLines[firstDuplicate]);
  }

  JsonValue parseArray(std::size_t depth) {
    checkDepth(depth);
    ++pos_; // '['
    JsonValue::Array elements;
    skipWhitespace();
    if (!atEnd() && peek() == ']') {
      ++pos_;
      return JsonValue(std::move(elements));
    }
    for (;;) {
      elements.push_back(parseValue(depth));
      skipWhitespace();
      if (atEnd()) fail("ended inside an array, expected ',' or ']'");
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      if (peek() == ']') {
        ++pos_;
        break;
      }
      fail("expected ',' or ']' after an array element, found " + describeHere());
    }
    return JsonValue(std::move(elements));
  }

  void parseWord(std::string_view word) {
    if (text_.substr(pos_, word.size()) != word) fail("expected a value, found " + describeHere());
    pos_ += word.size();
  }

  double parseNumber() {
    // Check the RFC 8259 grammar first: from_chars alone would accept "01", ".5" and "1.".
    const std::size_t start = pos_;
    auto digits = [&] {
      const std::size_t from = pos_;
      while (!atEnd() && peek() >= '0' && peek() <= '9')
        ++pos_;
      return pos_ - from;
    };
    if (peek() == '-') ++pos_;
    if (atEnd() || !(peek() >= '0' && peek() <= '9'))
      fail("has a malformed number: expected a digit after '-'");
    if (peek() == '0') {
      ++pos_;
      if (!atEnd() && peek() >= '0' && peek() <= '9')
        fail("has a malformed number: leading zeros are not allowed");
    } else {
      digits();
    }
    if (!atEnd() && peek() == '.') {
      ++pos_;
      if (digits() == 0) fail("has a malformed number: expected a digit after '.'");
    }
    if (!atEnd() && (peek() == 'e' || peek() == 'E')) {
      ++pos_;
      if (!atEnd() && (peek() == '+' || peek() == '-')) ++pos_;
      if (digits() == 0) fail("has a malformed number: expected a digit in the exponent");
    }
    double result = 0.0;
    const char* first = text_.data() + start;
    const char* last = text_.data() + pos_;
    const auto [end, error] = std::from_chars(first, last, result);
    if (error == std::errc::result_out_of_range) {
      // Underflow to zero is harmless; overflow is not representable.
      bool nonZeroMantissa = false;
      for (const char* p = first; p != last && *p != 'e' && *p != 'E'; ++p)
        nonZeroMantissa |= (*p >= '1' && *p <= '9');
      const std::string_view literal(first, static_cast<std::size_t>(last - first));
      const std::size_t e = literal.find_first_of("eE");
      const bool negativeExponent =
          e != std::string_view::npos && e + 1 < literal.size() && literal[e + 1] == '-';
      if (nonZeroMantissa && !negativeExponent)
        fail("has the number " + std::string(literal) + ", too large for a double");
      return 0.0;
    }
    if (error != std::errc{} || end != last) fail("has a malformed number");
    return result;
  }

  unsigned hex4() {
    if (text_.size() - pos_ < 4) fail("ended inside a \\u escape");
    unsigned code = 0;
    for (int i = 0; i < 4; ++i) {
      const char c = text_[pos_++];
      code <<= 4;
      if (c >= '0' && c <= '9')
        code |= static_cast<unsigned>(c - '0');
      else if (c >= 'a' && c <= 'f')
        code |= static_cast<unsigned>(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F')
        code |= static_cast<unsigned>(c - 'A' + 10);
      else
        fail("has a \\u escape with a non-hexadecimal digit");
    }
    return code;
  }

  static void appendUtf8(std::string& out, unsigned code) {
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  // Length of the valid UTF-8 sequence at pos_ (a non-ASCII lead byte), or 0.
  std::size_t utf8SequenceLength() const {
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text_[pos_ + i]); };
    const unsigned char lead = byte(0);
    std::size_t length = 0;
    unsigned code = 0;
    if (lead >= 0xC2 && lead <= 0xDF)
      length = 2, code = lead & 0x1F;
    else if (lead >= 0xE0 && lead <= 0xEF)
      length = 3, code = lead & 0x0F;
    else if (lead >= 0xF0 && lead <= 0xF4)
      length = 4, code = lead & 0x07;
    else
      return 0;
    if (text_.size() - pos_ < length) return 0;
    for (std::size_t i = 1; i < length; ++i) {
      if ((byte(i) & 0xC0) != 0x80) return 0;
      code = (code << 6) | (byte(i) & 0x3F);
    }
    const bool overlong = (length == 3 && code < 0x800) || (length == 4 && code < 0x10000);
    const bool surrogate = code >= 0xD800 && code <= 0xDFFF;
    if (overlong || surrogate || code > 0x10FFFF) return 0;
    return length;
  }

  std::string parseString() {
    ++pos_; // opening quote
    std::string out;
    for (;;) {
      if (atEnd()) fail("ended inside a string");
      const unsigned char c = static_cast<unsigned char>(peek());
      if (c == '"') {
        ++pos_;
        return out;
      }
      if (c < 0x20)
        fail(c == '\n' ? "has a line break inside a string (write it as \\n)"
                       : "has an unescaped control character inside a string");
      if (c == '\\') {
        ++pos_;
        if (atEnd()) fail("ended inside a string");
        const char e = text_[pos_++];
        switch (e) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          unsigned code = hex4();
          if (code >= 0xDC00 && code <= 0xDFFF)
            fail("has a \\u escape with a low surrogate that follows no high surrogate");
          if (code >= 0xD800 && code <= 0xDBFF) {
            if (text_.substr(pos_, 2) != "\\u")
              fail("has a \\u escape with a high surrogate not followed by a low one");
            pos_ += 2;
            const unsigned low = hex4();
            if (low < 0xDC00 || low > 0xDFFF)
              fail("has a \\u escape with a high surrogate not followed by a low one");
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          }
          appendUtf8(out, code);
          break;
        }
        default:
          --pos_;
          fail("has an unknown escape \\" + describeHere());
        }
        continue;
      }
      if (c < 0x80) {
        out += static_cast<char>(c);
        ++pos_;
        continue;
      }
      const std::size_t length = utf8SequenceLength();
      if (length == 0) fail("has invalid UTF-8 in a string");
      out.append(text_.substr(pos_, length));
      pos_ += length;
    }
  }

  std::string_view text_;
  const std::string& source_;
  const Limits& limits_;
  std::size_t pos_ = 0;
  long line_ = 1;
  std::size_t valueCount_ = 0; // values begun so far, against limits_.maxJsonValues
};

JsonDocument parseJson(std::string_view text, std::string source, const Limits& limits) {
  JsonDocument doc;
  doc.source = std::move(source);
  doc.value = JsonParser(text, doc.source, limits).parseDocument();
  return doc;
}

JsonDocument readJsonFile(const std::filesystem::path& file, const Limits& limits) {
  return parseJson(readFileBytes(file, limits.maxJsonBytes), file.string(), limits);
}

// ---------------------------------------------------------------------------------------------
// Writer

namespace {

void writeNumber(std::string& out, double d) {
  if (!std::isfinite(d)) throw std::domain_error("JSON cannot represent NaN or infinity");
  char buffer[32];
  // Whole numbers as integers ("3000000000", not "3e+09"); the rest in the shortest form that
  // reads back to the same double.
  const bool whole = std::floor(d) == d && std::abs(d) < 1e17 && !(d == 0 && std::signbit(d));
  const auto [end, error] =
      whole ? std::to_chars(buffer, buffer + sizeof buffer, static_cast<long long>(d))
            : std::to_chars(buffer, buffer + sizeof buffer, d);
  if (error != std::errc{}) throw std::logic_error("cannot format a double");
  out.append(buffer, end);
}

void writeString(std::string& out, std::string_view s) {
  static constexpr char hexDigits[] = "0123456789abcdef";
  out += '"';
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x80) {
      // Copy a valid UTF-8 sequence; replace anything else with U+FFFD.
      std::size_t length = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 ? 2 : 0;
      if (c > 0xF4 || i + length > s.size()) length = 0;
      unsigned code = length == 2 ? c & 0x1F : length == 3 ? c & 0x0F : c & 0x07;
      for (std::size_t k = 1; k < length && length; ++k) {
        const unsigned char next = static_cast<unsigned char>(s[i + k]);
        if ((next & 0xC0) != 0x80)
          length = 0;
        else
          code = (code << 6) | (next & 0x3F);
      }
      if (length == 3 && (code < 0x800 || (code >= 0xD800 && code <= 0xDFFF))) length = 0;
      if (length == 4 && (code < 0x10000 || code > 0x10FFFF)) length = 0;
      if (length == 0) {
        out += "\xEF\xBF\xBD";
        ++i;
      } else {
        out.append(s.substr(i, length));
        i += length;
      }
      continue;
    }
    switch (c) {
    case '"':
      out += "\\\"";
      break;
    case '\\':
      out += "\\\\";
      break;
    case '\n':
      out += "\\n";
      break;
    case '\r':
      out += "\\r";
      break;
    case '\t':
      out += "\\t";
      break;
    case '\b':
      out += "\\b";
      break;
    case '\f':
      out += "\\f";
      break;
    default:
      if (c < 0x20) {
        out += "\\u00";
        out += hexDigits[c >> 4];
        out += hexDigits[c & 0xF];
      } else {
        out += static_cast<char>(c);
      }
    }
    ++i;
  }
  out += '"';
}

bool isScalar(const JsonValue& v) {
  return !v.isArray() && !v.isObject();
}

// Arrays of a few scalars ([x, y, z], [first, last]) stay on one line in pretty output.
bool fitsOnOneLine(const JsonValue::Array& a) {
  return a.size() <= 16 && std::all_of(a.begin(), a.end(), [](const JsonValue& v) {
           return isScalar(v) && (!v.isString() || v.asString().size() <= 24);
         });
}

void write(std::string& out, const JsonValue& v, JsonStyle style, int indent) {
  const bool pretty = style == JsonStyle::Pretty;
  auto newline = [&](int level) {
    if (!pretty) return;
    out += '\n';
    out.append(static_cast<std::size_t>(2 * level), ' ');
  };
  switch (v.type()) {
  case JsonValue::Type::Null:
    out += "null";
    return;
  case JsonValue::Type::Bool:
    out += v.asBool() ? "true" : "false";
    return;
  case JsonValue::Type::Number:
    writeNumber(out, v.asNumber());
    return;
  case JsonValue::Type::String:
    writeString(out, v.asString());
    return;
  case JsonValue::Type::Array: {
    const JsonValue::Array& a = v.asArray();
    if (a.empty()) {
      out += "[]";
      return;
    }
    const bool oneLine = pretty && fitsOnOneLine(a);
    out += '[';
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (i) out += oneLine ? ", " : ",";
      if (!oneLine) newline(indent + 1);
      write(out, a[i], style, indent + 1);
    }
    if (!oneLine) newline(indent);
    out += ']';
    return;
  }
  case JsonValue::Type::Object: {
    const JsonValue::Object& o = v.asObject();
    if (o.empty()) {
      out += "{}";
      return;
    }
    out += '{';
    for (std::size_t i = 0; i < o.size(); ++i) {
      if (i) out += ',';
      newline(indent + 1);
      writeString(out, o[i].key);
      out += pretty ? ": " : ":";
      write(out, o[i].value, style, indent + 1);
    }
    newline(indent);
    out += '}';
    return;
  }
  }
}

} // namespace

std::string writeJson(const JsonValue& value, JsonStyle style) {
  std::string out;
  write(out, value, style, 0);
  if (style == JsonStyle::Pretty) out += '\n';
  return out;
}

void writeJsonFile(const std::filesystem::path& file, const JsonValue& value, JsonStyle style) {
  writeFileAtomically(file, writeJson(value, style));
}

// ---------------------------------------------------------------------------------------------
// JsonNode

JsonNode JsonDocument::root() const {
  return JsonNode(value, source);
}

JsonNode::JsonNode(const JsonValue& value, const std::string& source, std::string path)
    : value_(&value), source_(&source), path_(std::move(path)) {}

std::string JsonNode::describe() const {
  return path_.empty() ? std::string("the document") : "\"" + path_ + "\"";
}

void JsonNode::fail(const std::string& reason) const {
  const long line = value_->line();
  throw InputError(*source_, describe() + " " + reason,
                   line > 0 ? std::optional<long>(line) : std::nullopt);
}

void JsonNode::failType(const char* expected) const {
  fail(std::string("must be ") + expected + ", not " + toString(type()));
}

namespace {
std::string childPath(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}
} // namespace

JsonNode JsonNode::get(std::string_view key) const {
  if (const auto child = find(key)) return *child;
  fail("is missing \"" + std::string(key) + "\"");
}

std::optional<JsonNode> JsonNode::find(std::string_view key) const {
  if (!value_->isObject()) failType("an object");
  if (const JsonValue* child = value_->find(key))
    return JsonNode(*child, *source_, childPath(path_, key));
  return std::nullopt;
}

bool JsonNode::has(std::string_view key) const {
  return find(key).has_value();
}

void JsonNode::allowOnly(std::initializer_list<std::string_view> keys) const {
  if (!value_->isObject()) failType("an object");
  for (const JsonMember& m : value_->asObject()) {
    if (std::find(keys.begin(), keys.end(), m.key) != keys.end()) continue;
    std::string known;
    for (const std::string_view k : keys)
      known += (known.empty() ? "" : ", ") + std::string(k);
    JsonNode(m.value, *source_, childPath(path_, m.key))
        .fail("is not a known key here (known: " + known + ")");
  }
}

std::vector<std::pair<std::string, JsonNode>> JsonNode::members() const {
  if (!value_->isObject()) failType("an object");
  std::vector<std::pair<std::string, JsonNode>> result;
  result.reserve(value_->size());
  for (const JsonMember& m : value_->asObject())
    result.emplace_back(m.key, JsonNode(m.value, *source_, childPath(path_, m.key)));
  return result;
}

std::size_t JsonNode::size() const {
  if (!value_->isArray() && !value_->isObject()) failType("an array or an object");
  return value_->size();
}

JsonNode JsonNode::at(std::size_t index) const {
  if (!value_->isArray()) failType("an array");
  const JsonValue::Array& a = value_->asArray();
  if (index >= a.size())
    fail("has " + std::to_string(a.size()) + " elements, needs at least " +
         std::to_string(index + 1));
  return JsonNode(a[index], *source_, path_ + "[" + std::to_string(index) + "]");
}

std::vector<JsonNode> JsonNode::elements() const {
  if (!value_->isArray()) failType("an array");
  const JsonValue::Array& a = value_->asArray();
  std::vector<JsonNode> result;
  result.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    result.emplace_back(a[i], *source_, path_ + "[" + std::to_string(i) + "]");
  return result;
}

std::vector<JsonNode> JsonNode::elements(std::size_t minCount, std::size_t maxCount) const {
  if (!value_->isArray()) failType("an array");
  const std::size_t n = value_->size();
  if (n < minCount || n > maxCount) {
    if (minCount == maxCount)
      fail("must have " + std::to_string(minCount) + " elements, not " + std::to_string(n));
    fail("must have " + std::to_string(minCount) + " to " + std::to_string(maxCount) +
         " elements, not " + std::to_string(n));
  }
  return elements();
}

bool JsonNode::asBool() const {
  if (!value_->isBool()) failType("true or false");
  return value_->asBool();
}

double JsonNode::asNumber() const {
  if (!value_->isNumber()) failType("a number");
  return value_->asNumber();
}

namespace {
std::string formatNumber(double d) {
  std::string s;
  writeNumber(s, d);
  return s;
}
} // namespace

double JsonNode::asNumber(double min, double max) const {
  const double d = asNumber();
  if (d < min || d > max)
    fail("must be between " + formatNumber(min) + " and " + formatNumber(max) + ", not " +
         formatNumber(d));
  return d;
}

std::int64_t JsonNode::asInteger(std::int64_t min, std::int64_t max) const {
  if (!value_->isNumber()) failType("an integer");
  const double d = value_->asNumber();
  if (std::floor(d) != d) fail("must be an integer, not " + formatNumber(d));
  if (d < static_cast<double>(min) || d > static_cast<double>(max))
    fail("must be an integer from " + std::to_string(min) + " to " + std::to_string(max) +
         ", not " + formatNumber(d));
  return static_cast<std::int64_t>(d);
}

int JsonNode::asInt(int min, int max) const {
  return static_cast<int>(asInteger(min, max));
}

int JsonNode::asIndex(std::size_t count, std::string_view ofWhat) const {
  if (!value_->isNumber()) failType("an index (a non-negative integer)");
  const double d = value_->asNumber();
  if (std::floor(d) != d) fail("must be an index (a non-negative integer), not " + formatNumber(d));
  if (d < 0 || d >= static_cast<double>(count) || d > INT32_MAX) {
    std::string reason = "is " + formatNumber(d) + ", out of range: ";
    if (count == 0)
      reason += "there are no ";
    else
      reason +=
          "needs 0 to " + std::to_string(count - 1) + " for the " + std::to_string(count) + " ";
    fail(reason + (ofWhat.empty() ? std::string("elements") : std::string(ofWhat)));
  }
  return static_cast<int>(d);
}

const std::string& JsonNode::asString() const {
  if (!value_->isString()) failType("a string");
  return value_->asString();
}

const std::string& JsonNode::asNonEmptyString() const {
  const std::string& s = asString();
  if (s.empty()) fail("must not be empty");
  return s;
}

const std::string& JsonNode::asOneOf(std::initializer_list<std::string_view> choices) const {
  std::string list;
  for (const std::string_view c : choices)
    list += (list.empty() ? "" : ", ") + std::string(c);
  if (!value_->isString()) fail("must be one of " + list + ", not " + toString(type()));
  const std::string& s = value_->asString();
  if (std::find(choices.begin(), choices.end(), s) == choices.end())
    fail("must be one of " + list + ", not \"" + s + "\"");
  return s;
}

} // namespace mensura
