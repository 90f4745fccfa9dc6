#pragma once
// A small JSON library for Mensura's files (manifests, measurement definitions, designs,
// reports): RFC 8259, no third-party code. Three pieces:
//   JsonValue     the document tree. Objects keep insertion order, so written files are
//                 deterministic and diff well.
//   parseJson     text -> JsonDocument, strict (UTF-8, no duplicate keys, no trailing commas),
//                 bounded by Limits (size, nesting depth). Errors are InputError with a line.
//   JsonNode      a read-only view of one value that knows its file and its path in the
//                 document, so that checks read as one line and fail with a message such as
//                   set/manifest.json:3: "up" must be one of x, y, z, -x, -y, -z
// Writing: writeJson(value, JsonStyle::Pretty | Compact); doubles are written so that they
// read back bit for bit.
//
//   const JsonDocument doc = readJsonFile(path);
//   const JsonNode root = doc.root();
//   root.allowOnly({"name", "units", "up"});
//   const std::string name = root.get("name").asString();
//   const int count = root.get("count").asInt(0, 1000);
//   if (const auto up = root.find("up")) axis = up->asOneOf({"x", "y", "z"});

#include "core/common/Limits.h"

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace mensura {

struct JsonMember;

class JsonValue {
public:
  enum class Type { Null, Bool, Number, String, Array, Object };
  using Array = std::vector<JsonValue>;
  using Object = std::vector<JsonMember>; // in insertion order; keys are unique

  JsonValue() = default; // null
  JsonValue(std::nullptr_t);
  JsonValue(bool b);
  JsonValue(double d);
  JsonValue(int i);
  JsonValue(long i);
  JsonValue(long long i);
  JsonValue(unsigned i);
  JsonValue(unsigned long i);
  JsonValue(unsigned long long i);
  JsonValue(const char* s);
  JsonValue(std::string s);
  JsonValue(std::string_view s);
  JsonValue(Array a);
  JsonValue(Object o);

  static JsonValue array(std::initializer_list<JsonValue> elements = {});
  static JsonValue object(); // use set() to add members
  // A number array from any range of arithmetic values: JsonValue::numbers(vector3).
  template <typename Range> static JsonValue numbers(const Range& values);

  Type type() const { return static_cast<Type>(data_.index()); }
  bool isNull() const { return type() == Type::Null; }
  bool isBool() const { return type() == Type::Bool; }
  bool isNumber() const { return type() == Type::Number; }
  bool isString() const { return type() == Type::String; }
  bool isArray() const { return type() == Type::Array; }
  bool isObject() const { return type() == Type::Object; }

  // Unchecked-by-the-user access: the wrong type is a programming error (std::logic_error).
  // To check input, use JsonNode, which reports the file, line and path instead.
  bool asBool() const;
  double asNumber() const;
  const std::string& asString() const;
  const Array& asArray() const;
  Array& asArray();
  const Object& asObject() const;

  // Objects: the member's value, or nullptr if absent (linear search).
  const JsonValue* find(std::string_view key) const;
  // Sets a member (replacing an existing one with that key, else appending) and returns the
  // stored value, which stays valid until this object gets another member. *this must be an
  // object (or null, which becomes an empty object).
  JsonValue& set(std::string key, JsonValue value);
  // Appends to an array (null becomes an empty array) and returns the stored element.
  JsonValue& push(JsonValue value);
  // Elements of an array or members of an object.
  std::size_t size() const;

  // 1-based line where the value starts in the parsed text; 0 for values built in code.
  long line() const { return line_; }

  friend bool operator==(const JsonValue& a, const JsonValue& b); // ignores line()

private:
  friend class JsonParser;
  std::variant<std::nullptr_t, bool, double, std::string, Array, Object> data_;
  long line_ = 0;
};

struct JsonMember {
  std::string key;
  JsonValue value;
  friend bool operator==(const JsonMember&, const JsonMember&) = default;
};

// Defined here, where JsonMember is complete: clang (with libstdc++ 12) instantiates the
// variant's destructor in a constructor body, which needs the complete Object type.
inline JsonValue::JsonValue(std::nullptr_t) {}
inline JsonValue::JsonValue(bool b) : data_(b) {}
inline JsonValue::JsonValue(double d) : data_(d) {}
inline JsonValue::JsonValue(int i) : data_(static_cast<double>(i)) {}
inline JsonValue::JsonValue(long i) : data_(static_cast<double>(i)) {}
inline JsonValue::JsonValue(long long i) : data_(static_cast<double>(i)) {}
inline JsonValue::JsonValue(unsigned i) : data_(static_cast<double>(i)) {}
inline JsonValue::JsonValue(unsigned long i) : data_(static_cast<double>(i)) {}
inline JsonValue::JsonValue(unsigned long long i) : data_(static_cast<double>(i)) {}
inline JsonValue::JsonValue(const char* s) : data_(std::string(s)) {}
inline JsonValue::JsonValue(std::string s) : data_(std::move(s)) {}
inline JsonValue::JsonValue(std::string_view s) : data_(std::string(s)) {}
inline JsonValue::JsonValue(Array a) : data_(std::move(a)) {}
template <typename Range> JsonValue JsonValue::numbers(const Range& values) {
  Array a;
  for (const auto& v : values)
    a.emplace_back(static_cast<double>(v));
  return JsonValue(std::move(a));
}

const char* toString(JsonValue::Type type); // "null", "a boolean", "a number", ... for messages

class JsonNode;

// A parsed document: its source name (the file path, for messages) and its tree.
struct JsonDocument {
  std::string source;
  JsonValue value;

  JsonNode root() const;
};

// text:   in, the JSON text (UTF-8; a leading byte order mark is skipped)
// source: in, the name used in error messages, usually the file path
// limits: in, maxJsonBytes and maxJsonDepth are enforced
// Throws InputError(source, reason, line) on any syntax error, invalid UTF-8, a lone
// surrogate, a number too large for a double, a duplicate key, or a limit exceeded.
JsonDocument parseJson(std::string_view text, std::string source,
                       const Limits& limits = defaultLimits);
// Reads and parses a file; the source in messages is the path as given. Checks the file size
// against limits.maxJsonBytes before reading it.
JsonDocument readJsonFile(const std::filesystem::path& file, const Limits& limits = defaultLimits);

enum class JsonStyle {
  Pretty,  // two-space indent, one member per line, short scalar arrays kept on one line
  Compact, // no whitespace at all
};
// The text of `value`, ending in a newline when Pretty. Numbers use the shortest form that
// reads back to the same double. Throws std::domain_error for NaN or infinity, which JSON
// cannot represent. Invalid UTF-8 in strings is written as U+FFFD.
std::string writeJson(const JsonValue& value, JsonStyle style = JsonStyle::Pretty);
// Writes writeJson(value, style) to `file` atomically (core/io/AtomicFile.h); throws InputError
// naming the file when the OS refuses (permissions, disk full, missing folder).
void writeJsonFile(const std::filesystem::path& file, const JsonValue& value,
                   JsonStyle style = JsonStyle::Pretty);

// A read-only view of one value in a JsonDocument, for checking input. Every accessor either
// returns a value of the asked type and range or throws InputError naming the file, the line
// of the value and its path in the document ("measurements[2].from"). The view refers to the
// document, which must outlive it.
class JsonNode {
public:
  JsonNode(const JsonValue& value, const std::string& source, std::string path = {});

  const JsonValue& value() const { return *value_; }
  const std::string& source() const { return *source_; }
  const std::string& path() const { return path_; }
  long line() const { return value_->line(); }
  JsonValue::Type type() const { return value_->type(); }
  bool isNull() const { return value_->isNull(); }

  // Objects. get() throws when the key is missing (or this is not an object); find() returns
  // nullopt when it is missing. allowOnly() rejects keys not in the list, catching typos.
  JsonNode get(std::string_view key) const;
  std::optional<JsonNode> find(std::string_view key) const;
  bool has(std::string_view key) const;
  void allowOnly(std::initializer_list<std::string_view> keys) const;
  std::vector<std::pair<std::string, JsonNode>> members() const;

  // Arrays. size() also counts an object's members.
  std::size_t size() const;
  JsonNode at(std::size_t index) const;
  std::vector<JsonNode> elements() const;
  // The array, checked to hold between min and max elements.
  std::vector<JsonNode> elements(std::size_t minCount, std::size_t maxCount) const;

  // Scalars.
  bool asBool() const;
  double asNumber() const; // always finite: JSON has no NaN
  double asNumber(double min, double max) const;
  // Rejects non-integers ("2.5", "1e300") and values outside [min, max].
  // The default range is that of the integers a double holds exactly (±(2^53 - 1)).
  std::int64_t asInteger(std::int64_t min = -((std::int64_t{1} << 53) - 1),
                         std::int64_t max = (std::int64_t{1} << 53) - 1) const;
  int asInt(int min = std::numeric_limits<int>::min(),
            int max = std::numeric_limits<int>::max()) const;
  // An index into something of `count` elements: an integer in [0, count).
  int asIndex(std::size_t count, std::string_view ofWhat = "") const;
  const std::string& asString() const;
  const std::string& asNonEmptyString() const;
  // A string that must be one of `choices`; the message lists them.
  const std::string& asOneOf(std::initializer_list<std::string_view> choices) const;

  // Throws InputError(source, "<what> <reason>", line), where <what> is the quoted path
  // ("\"measurements[2].from\"") or "the document" at the root. For the caller's own checks:
  //   node.fail("refers to unknown landmark \"nose\"");
  [[noreturn]] void fail(const std::string& reason) const;
  // The quoted path as used in messages.
  std::string describe() const;

private:
  [[noreturn]] void failType(const char* expected) const;
  const JsonValue* value_;
  const std::string* source_;
  std::string path_;
};

} // namespace mensura
