#include "core/io/Json.h"

#include "core/common/InputError.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <limits>
#include <random>

using namespace mensura;

namespace {
// The message of the InputError that parsing `text` throws, or "" if it parses.
QString parseError(std::string_view text, const Limits& limits = defaultLimits) {
  try {
    parseJson(text, "in.json", limits);
  } catch (const InputError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

// The message of the InputError that `check` throws on the document `text`, or "".
template <typename Check> QString checkError(std::string_view text, Check check) {
  const JsonDocument doc = parseJson(text, "set/manifest.json");
  try {
    check(doc.root());
  } catch (const InputError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}
} // namespace

class JsonTest : public QObject {
  Q_OBJECT
private slots:
  void parsesEveryType() {
    const JsonDocument doc =
        parseJson(R"({"n": null, "t": true, "f": false, "x": -12.5e1, "s": "hi", "a": [1, [2]],
                      "o": {}})",
                  "in.json");
    const JsonValue& v = doc.value;
    QVERIFY(v.isObject());
    QCOMPARE(v.size(), std::size_t{7});
    QVERIFY(v.find("n")->isNull());
    QCOMPARE(v.find("t")->asBool(), true);
    QCOMPARE(v.find("f")->asBool(), false);
    QCOMPARE(v.find("x")->asNumber(), -125.0);
    QCOMPARE(v.find("s")->asString(), std::string("hi"));
    QCOMPARE(v.find("a")->asArray()[1].asArray()[0].asNumber(), 2.0);
    QCOMPARE(v.find("o")->size(), std::size_t{0});
    QVERIFY(v.find("missing") == nullptr);
  }

  void keepsInsertionOrder() {
    const JsonDocument doc = parseJson(R"({"z": 1, "a": 2, "m": 3})", "in.json");
    const auto& members = doc.value.asObject();
    QCOMPARE(members[0].key, std::string("z"));
    QCOMPARE(members[1].key, std::string("a"));
    QCOMPARE(members[2].key, std::string("m"));
    QCOMPARE(writeJson(doc.value, JsonStyle::Compact), std::string(R"({"z":1,"a":2,"m":3})"));
  }

  void recordsLinesOfValues() {
    const JsonDocument doc = parseJson("{\n  \"a\": 1,\r\n  \"b\": [\n    true\n  ]\n}", "in.json");
    QCOMPARE(doc.value.line(), 1L);
    QCOMPARE(doc.value.find("a")->line(), 2L);
    QCOMPARE(doc.value.find("b")->line(), 3L);
    QCOMPARE(doc.value.find("b")->asArray()[0].line(), 4L);
  }

  void decodesEscapesAndSurrogatePairs() {
    const JsonDocument doc =
        parseJson("[\"\\\"\\\\\\/\\b\\f\\n\\r\\t\", \"\\u00e9\\u20AC\", \"\\ud83d\\ude00\", "
                  "\"caf\\u00E9\"]",
                  "in.json"); // moc mis-parses a raw string holding \"
    const auto& a = doc.value.asArray();
    QCOMPARE(a[0].asString(), std::string("\"\\/\b\f\n\r\t"));
    QCOMPARE(a[1].asString(), std::string("\xC3\xA9\xE2\x82\xAC")); // é €
    QCOMPARE(a[2].asString(), std::string("\xF0\x9F\x98\x80"));     // U+1F600
    QCOMPARE(a[3].asString(), std::string("caf\xC3\xA9"));
  }

  void acceptsRawUtf8AndByteOrderMark() {
    const JsonDocument doc =
        parseJson("\xEF\xBB\xBF[\"M\xC3\xA9tis \xF0\x9F\x98\x80\"]", "in.json");
    QCOMPARE(doc.value.asArray()[0].asString(), std::string("M\xC3\xA9tis \xF0\x9F\x98\x80"));
  }

  void rejectsMalformedText_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("message");
    QTest::newRow("empty") << ""
                           << "in.json:1: is empty, expected a JSON value (column 1)";
    QTest::newRow("blank") << "  \n "
                           << "in.json:2: is empty, expected a JSON value (column 2)";
    QTest::newRow("trailing comma array") << "[1, 2,]"
                                          << "in.json:1: expected a value, found ']' (column 7)";
    QTest::newRow("trailing comma object")
        << "{\"a\": 1,}"
        << "in.json:1: expected a member name in double quotes, found '}' (column 9)";
    QTest::newRow("missing colon")
        << "{\"a\" 1}"
        << "in.json:1: expected ':' after a member name, found '1' (column 6)";
    QTest::newRow("unquoted key")
        << "{a: 1}"
        << "in.json:1: expected a member name in double quotes, found 'a' (column 2)";
    QTest::newRow("unclosed array")
        << "[1, 2"
        << "in.json:1: ended inside an array, expected ',' or ']' (column 6)";
    QTest::newRow("unclosed object")
        << "{\"a\": 1"
        << "in.json:1: ended inside an object, expected ',' or '}' (column 8)";
    QTest::newRow("unclosed string") << "[\"abc"
                                     << "in.json:1: ended inside a string (column 6)";
    QTest::newRow("garbage after")
        << "{} x"
        << "in.json:1: has unexpected 'x' after the JSON value (column 4)";
    QTest::newRow("two values") << "1 2"
                                << "in.json:1: has unexpected '2' after the JSON value (column 3)";
    QTest::newRow("single quotes") << "['a']"
                                   << "in.json:1: expected a value, found ''' (column 2)";
    QTest::newRow("bad word") << "[tru]"
                              << "in.json:1: expected a value, found 't' (column 2)";
    QTest::newRow("NaN") << "[NaN]"
                         << "in.json:1: expected a value, found 'N' (column 2)";
    QTest::newRow("leading zero")
        << "[01]"
        << "in.json:1: has a malformed number: leading zeros are not allowed (column 3)";
    QTest::newRow("leading plus") << "[+1]"
                                  << "in.json:1: expected a value, found '+' (column 2)";
    QTest::newRow("bare dot")
        << "[1.]"
        << "in.json:1: has a malformed number: expected a digit after '.' (column 4)";
    QTest::newRow("dot first") << "[.5]"
                               << "in.json:1: expected a value, found '.' (column 2)";
    QTest::newRow("minus alone")
        << "[-]"
        << "in.json:1: has a malformed number: expected a digit after '-' (column 3)";
    QTest::newRow("empty exponent")
        << "[1e]"
        << "in.json:1: has a malformed number: expected a digit in the exponent (column 4)";
    QTest::newRow("overflow")
        << "[1e400]"
        << "in.json:1: has the number 1e400, too large for a double (column 7)";
    QTest::newRow("newline in string")
        << "[\"a\nb\"]"
        << "in.json:1: has a line break inside a string (write it as \\n) (column 4)";
    QTest::newRow("tab in string")
        << "[\"a\tb\"]"
        << "in.json:1: has an unescaped control character inside a string (column 4)";
    QTest::newRow("bad escape") << "[\"\\x\"]"
                                << "in.json:1: has an unknown escape \\'x' (column 4)";
    QTest::newRow("bad hex")
        << "[\"\\u12G4\"]"
        << "in.json:1: has a \\u escape with a non-hexadecimal digit (column 8)";
    QTest::newRow("lone high surrogate")
        << "[\"\\ud83d\"]"
        << "in.json:1: has a \\u escape with a high surrogate not followed by a low one (column 9)";
    QTest::newRow("lone low surrogate") << "[\"\\ude00\"]"
                                        << "in.json:1: has a \\u escape with a low surrogate that "
                                           "follows no high surrogate (column 9)";
    QTest::newRow("duplicate key") << "{\"a\": 1,\n \"b\": 2,\n \"a\": 3}"
                                   << "in.json:3: duplicate key \"a\"";
    QTest::newRow("error line")
        << "{\n\n  \"a\": [1,\n 2 3]}"
        << "in.json:4: expected ',' or ']' after an array element, found '3' (column 4)";
  }
  void rejectsMalformedText() {
    QFETCH(QString, text);
    QFETCH(QString, message);
    QCOMPARE(parseError(text.toStdString()), message);
  }

  void rejectsInvalidUtf8() {
    QCOMPARE(parseError("[\"M\xE9tis\"]"),
             QString("in.json:1: has invalid UTF-8 in a string (column 4)"));
    QCOMPARE(parseError("[\"\xC0\xAF\"]"),
             QString("in.json:1: has invalid UTF-8 in a string (column 3)")); // overlong
    QCOMPARE(parseError("[\"\xED\xA0\x80\"]"),
             QString("in.json:1: has invalid UTF-8 in a string (column 3)")); // surrogate
    QCOMPARE(parseError("[\"\xF0\x9F\x98\"]"),
             QString("in.json:1: has invalid UTF-8 in a string (column 3)")); // truncated
  }

  void firstDuplicateInTextOrderIsReported() {
    QCOMPARE(parseError("{\"b\": 1, \"a\": 1, \"a\": 2, \"b\": 2}"),
             QString("in.json:1: duplicate key \"a\""));
  }

  void enforcesDepthLimit() {
    Limits limits;
    limits.maxJsonDepth = 64;
    const std::string ok = std::string(64, '[') + std::string(64, ']');
    QCOMPARE(parseError(ok, limits), QString());
    const std::string deep = std::string(65, '[') + std::string(65, ']');
    QCOMPARE(
        parseError(deep, limits),
        QString(
            "in.json:1: nests arrays and objects deeper than the limit of 64 levels (column 65)"));
    // A million brackets must be refused, not overflow the stack.
    const std::string hostile(1'000'000, '[');
    QVERIFY(parseError(hostile).contains("deeper than the limit"));
    std::string objects;
    for (int i = 0; i < 100; ++i)
      objects += "{\"a\":";
    QVERIFY(parseError(objects).contains("deeper than the limit of 64 levels"));
  }

  void enforcesSizeLimit() {
    Limits limits;
    limits.maxJsonBytes = 10;
    QCOMPARE(parseError("[1,2,3,4,5,6]", limits),
             QString("in.json: too large: 13 bytes, limit 10 for a JSON file"));
  }

  void readsFilesAndChecksSizeBeforeReading() {
    QTemporaryDir dir;
    const std::filesystem::path file = dir.filePath("big.json").toStdString();
    writeJsonFile(file, JsonValue::array({1, 2, 3, 4, 5, 6}));
    QCOMPARE(readJsonFile(file).value, JsonValue::array({1, 2, 3, 4, 5, 6}));
    Limits limits;
    limits.maxJsonBytes = 4;
    try {
      readJsonFile(file, limits);
      QFAIL("no error");
    } catch (const InputError& e) {
      QCOMPARE(e.source(), file.string());
      QCOMPARE(e.reason(), std::string("too large: 19 bytes, limit 4"));
    }
    try {
      readJsonFile(dir.filePath("absent.json").toStdString());
      QFAIL("no error");
    } catch (const InputError& e) {
      QCOMPARE(e.reason(), std::string("file not found"));
    }
  }

  void numbersRoundTripExactly() {
    std::mt19937_64 random(7);
    std::uniform_int_distribution<std::uint64_t> bits;
    JsonValue values = JsonValue::array({0.1, 1.0 / 3.0, -0.0, 5e-324, 1.7976931348623157e308,
                                         123456789012345678.0, 1e21, 1e-7, 42, -7});
    for (int i = 0; i < 2000; ++i) {
      double d;
      do {
        const std::uint64_t b = bits(random);
        std::memcpy(&d, &b, sizeof d);
      } while (!std::isfinite(d));
      values.push(d);
    }
    for (const JsonStyle style : {JsonStyle::Pretty, JsonStyle::Compact}) {
      const JsonDocument back = parseJson(writeJson(values, style), "out.json");
      const auto& a = values.asArray();
      const auto& b = back.value.asArray();
      QCOMPARE(b.size(), a.size());
      for (std::size_t i = 0; i < a.size(); ++i) {
        const double x = a[i].asNumber(), y = b[i].asNumber();
        QVERIFY2(std::memcmp(&x, &y, sizeof x) == 0, std::to_string(x).c_str());
      }
    }
    QCOMPARE(writeJson(JsonValue(42), JsonStyle::Compact), std::string("42"));
    QCOMPARE(writeJson(JsonValue(0.1), JsonStyle::Compact), std::string("0.1"));
    QCOMPARE(writeJson(JsonValue(-2.5), JsonStyle::Compact), std::string("-2.5"));
  }

  void refusesToWriteNanAndInfinity() {
    QVERIFY_THROWS_EXCEPTION(std::domain_error,
                             writeJson(JsonValue(std::numeric_limits<double>::quiet_NaN())));
    QVERIFY_THROWS_EXCEPTION(std::domain_error,
                             writeJson(JsonValue(std::numeric_limits<double>::infinity())));
  }

  void stringsRoundTrip() {
    const std::string tricky = std::string("quote\" back\\ slash/ \x01\x1f ctl \t\n\r\b\f é € ") +
                               "\xF0\x9F\x98\x80" + std::string(1, '\0') + "end";
    const JsonValue v = JsonValue::array({tricky});
    const std::string text = writeJson(v, JsonStyle::Compact);
    QVERIFY(text.find('\0') == std::string::npos);
    QCOMPARE(parseJson(text, "out.json").value, v);
  }

  void writerReplacesInvalidUtf8() {
    const std::string text = writeJson(JsonValue(std::string("M\xE9tis")), JsonStyle::Compact);
    QCOMPARE(text, std::string("\"M\xEF\xBF\xBDtis\""));
    QCOMPARE(parseJson(text, "out.json").value.asString(), std::string("M\xEF\xBF\xBDtis"));
  }

  void writesPrettyAndCompact() {
    JsonValue v = JsonValue::object();
    v.set("name", "box");
    v.set("up", JsonValue::array({0, 1, 0}));
    JsonValue& parts = v.set("parts", JsonValue::object());
    parts.set("torso", JsonValue::array({JsonValue::array({0, 9}), 12}));
    parts.set("empty", JsonValue::object());
    v.set("list", JsonValue::array());
    QCOMPARE(
        writeJson(v, JsonStyle::Compact),
        std::string(
            R"({"name":"box","up":[0,1,0],"parts":{"torso":[[0,9],12],"empty":{}},"list":[]})"));
    QCOMPARE(writeJson(v), std::string("{\n"
                                       "  \"name\": \"box\",\n"
                                       "  \"up\": [0, 1, 0],\n"
                                       "  \"parts\": {\n"
                                       "    \"torso\": [\n"
                                       "      [0, 9],\n"
                                       "      12\n"
                                       "    ],\n"
                                       "    \"empty\": {}\n"
                                       "  },\n"
                                       "  \"list\": []\n"
                                       "}\n"));
    QCOMPARE(parseJson(writeJson(v), "out.json").value, v);
  }

  void setReplacesExistingKey() {
    JsonValue v = JsonValue::object();
    v.set("a", 1);
    v.set("b", 2);
    v.set("a", 3);
    QCOMPARE(writeJson(v, JsonStyle::Compact), std::string(R"({"a":3,"b":2})"));
    JsonValue fromNull;
    fromNull.set("x", true);
    QVERIFY(fromNull.isObject());
    JsonValue list;
    list.push(1).asNumber();
    QCOMPARE(list.size(), std::size_t{1});
  }

  void wrongTypeAccessIsAProgrammingError() {
    const JsonValue v(1.0);
    QVERIFY_THROWS_EXCEPTION(std::logic_error, v.asString());
    QVERIFY_THROWS_EXCEPTION(std::logic_error, v.asArray());
    QVERIFY_THROWS_EXCEPTION(std::logic_error, v.find("a"));
  }

  void nodeAccessorsReturnCheckedValues() {
    const JsonDocument doc = parseJson(
        R"({"name": "set", "count": 12, "up": "-y", "scale": 0.5, "flag": true,
            "list": [1, 2, 3], "nested": {"inner": [{"x": 5}]}})",
        "set/manifest.json");
    const JsonNode root = doc.root();
    root.allowOnly({"name", "count", "up", "scale", "flag", "list", "nested"});
    QCOMPARE(root.get("name").asNonEmptyString(), std::string("set"));
    QCOMPARE(root.get("count").asInt(0, 100), 12);
    QCOMPARE(root.get("count").asIndex(13), 12);
    QCOMPARE(root.get("up").asOneOf({"x", "y", "z", "-x", "-y", "-z"}), std::string("-y"));
    QCOMPARE(root.get("scale").asNumber(0, 1), 0.5);
    QCOMPARE(root.get("flag").asBool(), true);
    QCOMPARE(root.get("list").elements(3, 3).size(), std::size_t{3});
    QCOMPARE(root.get("list").at(2).asInt(), 3);
    QVERIFY(!root.find("absent"));
    QVERIFY(root.has("nested"));
    const JsonNode x = root.get("nested").get("inner").at(0).get("x");
    QCOMPARE(x.path(), std::string("nested.inner[0].x"));
    QCOMPARE(x.asInt(), 5);
    const auto members = root.members();
    QCOMPARE(members.size(), std::size_t{7});
    QCOMPARE(members[2].first, std::string("up"));
    QCOMPARE(members[2].second.path(), std::string("up"));
  }

  void nodeErrorsNameFileLineAndPath_data() {
    QTest::addColumn<int>("check");
    QTest::addColumn<QString>("message");
    QTest::newRow("one of")
        << 0 << "set/manifest.json:3: \"up\" must be one of x, y, z, -x, -y, -z, not \"w\"";
    QTest::newRow("missing") << 1 << "set/manifest.json:1: the document is missing \"units\"";
    QTest::newRow("type") << 2 << "set/manifest.json:2: \"name\" must be a string, not a number";
    QTest::newRow("non-integer") << 3
                                 << "set/manifest.json:4: \"count\" must be an integer, not 2.5";
    QTest::newRow("range")
        << 4 << "set/manifest.json:5: \"big\" must be an integer from 0 to 1000, not 1e+300";
    QTest::newRow("index")
        << 5
        << "set/manifest.json:6: \"list[1]\" is 7, out of range: needs 0 to 4 for the 5 vertices";
    QTest::newRow("negative index")
        << 6
        << "set/manifest.json:6: \"list[0]\" is -1, out of range: needs 0 to 4 for the 5 vertices";
    QTest::newRow("unknown key")
        << 7
        << "set/manifest.json:6: \"list\" is not a known key here (known: up, name, count, big)";
    QTest::newRow("array size") << 8 << "set/manifest.json:6: \"list\" must have 3 elements, not 2";
    QTest::newRow("element past end")
        << 9 << "set/manifest.json:6: \"list\" has 2 elements, needs at least 4";
    QTest::newRow("custom") << 10 << "set/manifest.json:6: \"list[1]\" refers to nothing";
    QTest::newRow("nested missing")
        << 11 << "set/manifest.json:7: \"nested.inner\" is missing \"x\"";
    QTest::newRow("not object") << 12
                                << "set/manifest.json:6: \"list\" must be an object, not an array";
    QTest::newRow("empty string") << 13 << "set/manifest.json:8: \"blank\" must not be empty";
    QTest::newRow("number range")
        << 14 << "set/manifest.json:4: \"count\" must be between 0 and 1, not 2.5";
  }
  void nodeErrorsNameFileLineAndPath() {
    QFETCH(int, check);
    QFETCH(QString, message);
    const char* text = "{\n"
                       "  \"name\": 5,\n"
                       "  \"up\": \"w\",\n"
                       "  \"count\": 2.5,\n"
                       "  \"big\": 1e300,\n"
                       "  \"list\": [-1, 7],\n"
                       "  \"nested\": {\"inner\": {}},\n"
                       "  \"blank\": \"\"\n"
                       "}";
    const auto run = [check](const JsonNode& root) {
      switch (check) {
      case 0:
        root.get("up").asOneOf({"x", "y", "z", "-x", "-y", "-z"});
        break;
      case 1:
        root.get("units");
        break;
      case 2:
        root.get("name").asString();
        break;
      case 3:
        root.get("count").asInt();
        break;
      case 4:
        root.get("big").asInteger(0, 1000);
        break;
      case 5:
        root.get("list").at(1).asIndex(5, "vertices");
        break;
      case 6:
        root.get("list").at(0).asIndex(5, "vertices");
        break;
      case 7:
        root.allowOnly({"up", "name", "count", "big"});
        break;
      case 8:
        root.get("list").elements(3, 3);
        break;
      case 9:
        root.get("list").at(3);
        break;
      case 10:
        root.get("list").at(1).fail("refers to nothing");
        break;
      case 11:
        root.get("nested").get("inner").get("x");
        break;
      case 12:
        root.get("list").get("x");
        break;
      case 13:
        root.get("blank").asNonEmptyString();
        break;
      case 14:
        root.get("count").asNumber(0, 1);
        break;
      }
    };
    QCOMPARE(checkError(text, run), message);
  }

  void integerAccessorRejectsUnsafeValues() {
    QVERIFY(checkError("[9007199254740993]", [](const JsonNode& n) {
              n.at(0).asInteger();
            }).contains("must be an integer from"));
    QVERIFY(checkError("[3000000000]", [](const JsonNode& n) {
              n.at(0).asInt();
            }).contains("must be an integer from -2147483648 to 2147483647, not 3000000000"));
    QCOMPARE(checkError("[-0.0]", [](const JsonNode& n) { QCOMPARE(n.at(0).asInt(), 0); }),
             QString());
    QCOMPARE(checkError("[1e2]", [](const JsonNode& n) { QCOMPARE(n.at(0).asInt(), 100); }),
             QString());
  }

  void builtValuesHaveNoLine() {
    JsonValue v = JsonValue::object();
    v.set("a", "text");
    const std::string source = "built";
    try {
      JsonNode(v, source).get("a").asNumber();
      QFAIL("no error");
    } catch (const InputError& e) {
      QCOMPARE(QString(e.what()), QString("built: \"a\" must be a number, not a string"));
    }
  }
};

QTEST_APPLESS_MAIN(JsonTest)
#include "JsonTest.moc"
