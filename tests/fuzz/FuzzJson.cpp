// libFuzzer target: the JSON parser and the measurement-definition file on top of it.
// Checks: a document that parses is written (compact and pretty) as text that parses back to
// the same tree; a measurement set that parses (with and without a template's counts) is
// written as a document that parses back to the same set, and never makes the writer throw.

#include "core/io/Json.h"
#include "core/io/MeasurementSetFile.h"
#include "tests/fuzz/FuzzSupport.h"
#include "tests/fuzz/FuzzTargets.h"

#include <algorithm>
#include <cmath>

namespace mensura::fuzz {
namespace {

// Equal trees, numbers within a relative 1e-12 (a unit normal is renormalised when re-read).
bool nearlyEqual(const JsonValue& a, const JsonValue& b) {
  if (a.type() != b.type()) return false;
  switch (a.type()) {
  case JsonValue::Type::Number:
    return std::abs(a.asNumber() - b.asNumber()) <=
           1e-12 * std::max({1.0, std::abs(a.asNumber()), std::abs(b.asNumber())});
  case JsonValue::Type::Array:
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!nearlyEqual(a.asArray()[i], b.asArray()[i])) return false;
    return true;
  case JsonValue::Type::Object:
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (a.asObject()[i].key != b.asObject()[i].key ||
          !nearlyEqual(a.asObject()[i].value, b.asObject()[i].value))
        return false;
    return true;
  default:
    return a == b;
  }
}

JsonDocument reparse(const JsonValue& value, JsonStyle style, const char* what) {
  const std::string text = writeJson(value, style);
  try {
    return parseJson(text, what);
  } catch (const InputError& e) {
    throw Defect(std::string("the parser refuses the writer's ") + what + ": " + e.what());
  }
}

void checkMeasurementSet(const JsonDocument& doc, std::optional<TopologySize> topology) {
  MeasurementSet set;
  if (!readOrRefuse([&] { set = parseMeasurementSet(doc, topology); })) return;
  const JsonValue written = measurementSetToJson(set);
  const JsonDocument again = reparse(written, JsonStyle::Pretty, "measurement set");
  MeasurementSet reread;
  try {
    reread = parseMeasurementSet(again, topology);
  } catch (const InputError& e) {
    throw Defect(std::string("a written measurement set does not read back: ") + e.what());
  }
  require(nearlyEqual(measurementSetToJson(reread), written),
          "a measurement set changes in a write and read back");
}

} // namespace

void fuzzJson(std::string_view bytes) {
  JsonDocument doc;
  if (!readOrRefuse([&] { doc = parseJson(bytes, "fuzz.json"); })) return;
  require(reparse(doc.value, JsonStyle::Compact, "compact JSON").value == doc.value,
          "a JSON document changes in a compact write and read back");
  require(reparse(doc.value, JsonStyle::Pretty, "pretty JSON").value == doc.value,
          "a JSON document changes in a pretty write and read back");

  checkMeasurementSet(doc, std::nullopt);
  checkMeasurementSet(doc, TopologySize{62, 120}); // the cylinders of tests/data/sets
}

} // namespace mensura::fuzz

MENSURA_LIBFUZZER_ENTRY(mensura::fuzz::fuzzJson)
