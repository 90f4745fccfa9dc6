#include "core/io/MeasurementTargetsFile.h"

#include "core/common/InputError.h"
#include "core/common/LengthUnit.h"
#include "core/io/DesignFormat.h"
#include "core/io/TextScanner.h"
#include "core/model/TargetRange.h"
#include "core/model/BodyMeasurements.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

namespace mensura {
namespace {

std::string validNames(const MeasurementSet& set) {
  std::string names;
  for (const MeasurementDefinition& m : set.measurements)
    names += (names.empty() ? "" : ", ") + m.name;
  return names;
}

} // namespace

std::vector<int> measurementsNamed(const std::string& name, const MeasurementSet& set) {
  if (const int i = set.indexOf(name); i >= 0) return {i};
  std::vector<int> indices;
  for (const BodyMeasurementInfo* info : findByIsoName(name))
    if (const int i = set.indexOf(info->name); i >= 0) indices.push_back(i);
  return indices;
}

bool isMeasurementTargets(const JsonDocument& doc) {
  const JsonNode root = doc.root();
  return root.type() == JsonValue::Type::Object && !root.has("format") &&
         (root.has("values") || root.has("measurements"));
}

Targets parseMeasurementTargets(const JsonDocument& doc, const MeasurementSet& set,
                                const MeasurementStatistics* statistics) {
  const JsonNode root = doc.root();
  // Three layouts name the same thing: a targets file ("values"), what mensura-cli measure
  // --json writes ("measurements") and a design (its "targets", always in mm).
  const bool design = root.has("format");
  if (design) {
    if (root.get("format").asString() != designFormatId)
      root.get("format").fail("must be \"" + std::string(designFormatId) +
                              "\" (a design) or absent (a measurements file)");
    root.allowOnly({"format", "version", "model", "unit", "parameters", "targets"});
  } else {
    root.allowOnly({"units", "values", "measurements", "sex"});
    if (root.has("values") == root.has("measurements"))
      root.fail(std::string(root.has("values") ? "has both \"values\" and \"measurements\"; give one"
                                               : "has no \"values\"") +
                " (an object of name: value; \"measurements\", as mensura-cli measure --json "
                "writes it, is read too)");
  }
  sexOfTargets(doc); // checked here too, so that a bad "sex" is refused wherever it is read
  const std::string units = design ? "mm" : root.get("units").asOneOf({"mm", "cm", "m", "in"});
  const double toMm = millimetresPer(*lengthUnitFromString(units));
  const JsonNode values =
      root.get(design ? "targets" : root.has("values") ? "values" : "measurements");
  if (values.type() != JsonValue::Type::Object) values.fail("must be an object of name: value");
  Targets targets(set.measurements.size());
  std::vector<std::string> givenAs(set.measurements.size()); // the key that set each target
  for (const auto& [name, node] : values.members()) {
    if (node.type() == JsonValue::Type::Null) continue; // measure's "could not be measured"
    const std::vector<int> indices = measurementsNamed(name, set);
    if (indices.empty())
      node.fail("is not a measurement of this model; valid names: " + validNames(set) +
                " (or their ISO 8559-1 / ISO 7250-1 names, see mensura-cli measurements)");
    if (node.type() != JsonValue::Type::Number)
      node.fail("must be a number (in " + units + "), not " + toString(node.type()));
    for (const int i : indices) {
      const bool mass = set.measurements[std::size_t(i)].isMass();
      const double mm = mass ? node.asNumber() : node.asNumber() * toMm; // a mass is in kg
      if (const std::string why = targetRangeProblem(mm, i, statistics, mass); !why.empty())
        node.fail(why);
      const auto at = std::size_t(i);
      if (!givenAs[at].empty())
        node.fail("sets " + set.measurements[at].name + ", which \"" + givenAs[at] +
                  "\" set already");
      givenAs[at] = name;
      targets[at] = mm;
    }
  }
  return targets;
}

std::string sexOfTargets(const JsonDocument& doc) {
  const JsonNode root = doc.root();
  if (!root.has("sex")) return "";
  return root.get("sex").asOneOf({"female", "male", "mixed"});
}

std::string sexOfCsvRow(const CsvTable& table, std::size_t row) {
  const auto column = table.findColumn("gender");
  if (!column) return "";
  std::string cell(text::trim(table.cell(row, *column)));
  for (char& c : cell)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  if (cell.empty()) return "";
  if (cell == "female" || cell == "f" || cell == "woman") return "female";
  if (cell == "male" || cell == "m" || cell == "man") return "male";
  throw InputError(table.source(),
                   "row " + std::to_string(row + 1) + ": Gender is '" + table.cell(row, *column) +
                       "'; expected Female or Male (or leave it blank)",
                   table.line(row));
}

Targets readMeasurementTargetsFile(const std::filesystem::path& file, const MeasurementSet& set,
                                   const MeasurementStatistics* statistics,
                                   const Limits& limits) {
  return parseMeasurementTargets(readJsonFile(file, limits), set, statistics);
}

JsonValue measurementTargetsToJson(const Targets& targets, const MeasurementSet& set) {
  JsonValue doc = JsonValue::object();
  doc.set("units", "mm");
  JsonValue& values = doc.set("values", JsonValue::object());
  for (std::size_t i = 0; i < targets.size() && i < set.measurements.size(); ++i)
    if (targets[i]) values.set(set.measurements[i].name, *targets[i]);
  return doc;
}

std::string ansurColumnOf(const MeasurementDefinition& measurement) {
  if (!measurement.ansurColumn.empty()) return measurement.ansurColumn;
  const BodyMeasurementInfo* info = findBodyMeasurement(measurement.name);
  return info ? info->ansurColumn : std::string();
}

double valueFromAnsurCell(const MeasurementDefinition& measurement, double cell) {
  return measurement.isMass() ? cell / 10.0 : cell;
}

void requireMeasurementColumns(const CsvTable& table, const MeasurementSet& set) {
  std::string expected;
  for (const MeasurementDefinition& m : set.measurements) {
    const std::string column = ansurColumnOf(m);
    if (column.empty()) continue;
    if (table.findColumn(column)) return;
    expected += (expected.empty() ? "" : ", ") + column;
  }
  std::string found;
  for (const std::string& name : table.header()) {
    if (found.size() > 120) {
      found += ", ...";
      break;
    }
    found += (found.empty() ? "" : ", ") + text::quoted(name);
  }
  const auto isNumber = [](const std::string& cell) {
    double value = 0.0;
    const std::string_view t(cell);
    const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), value);
    return !t.empty() && error == std::errc{} && end == t.data() + t.size();
  };
  std::string hint;
  if (std::all_of(table.header().begin(), table.header().end(), isNumber))
    hint = "; it looks like data: the first row must name the columns";
  if (table.columnCount() == 1)
    for (const char separator : {';', '\t', '|'})
      if (table.header().front().find(separator) != std::string::npos) {
        hint = std::string("; it is one column: are the cells separated by '") +
               (separator == '\t' ? "\\t" : std::string(1, separator)) +
               "' instead of commas?";
        break;
      }
  throw InputError(table.source(),
                   "no column holds a measurement of this model (the header has " + found +
                       hint + "); expected one or more of the ANSUR II columns: " +
                       (expected.empty() ? std::string("(the model has none)") : expected),
                   1);
}

Targets targetsFromCsvRow(const CsvTable& table, std::size_t row, const MeasurementSet& set,
                          const MeasurementStatistics* statistics) {
  if (row >= table.rowCount())
    throw InputError(table.source(), "has " + std::to_string(table.rowCount()) +
                                         " data rows; row " + std::to_string(row + 1) +
                                         " does not exist");
  Targets targets(set.measurements.size());
  for (std::size_t i = 0; i < set.measurements.size(); ++i) {
    const std::string column = ansurColumnOf(set.measurements[i]);
    if (column.empty()) continue;
    const auto c = table.findColumn(column);
    if (!c) continue;
    const std::string& cell = table.cell(row, *c);
    if (cell.find_first_not_of(" \t") == std::string::npos) continue; // blank: not measured
    const double mm = valueFromAnsurCell(set.measurements[i], table.number(row, *c));
    if (const std::string why =
            targetRangeProblem(mm, int(i), statistics, set.measurements[i].isMass());
        !why.empty())
      throw InputError(table.source(),
                       "column \"" + column + "\" (" + set.measurements[i].name + ") " + why,
                       table.line(row));
    targets[i] = mm;
  }
  return targets;
}

} // namespace mensura
