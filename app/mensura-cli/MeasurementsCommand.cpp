// mensura-cli measurements: every measurement of the built-in catalogue, a training set or a
// model, for people without the source: name, label, kind, ANSUR II column and the ISO 8559-1
// and ISO 7250-1 terms (which targets files may use instead of the names). A table, JSON, or
// the Markdown page docs/measurements.md is generated from (tools/measurement-docs.sh).
#include "CommandLine.h"
#include "Subcommands.h"

#include "core/io/Json.h"
#include "core/io/MeasurementTargetsFile.h"
#include "core/io/ModelFile.h"
#include "core/io/TrainingSetFile.h"
#include "core/model/BodyMeasurements.h"

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace mensura::cli {
namespace {

struct Row {
  std::string name, label, kind, group, ansurColumn, iso8559, iso7250, definition;
  std::vector<std::string> aliases;
};

Row catalogueRow(const BodyMeasurementInfo& info) {
  return {info.name,          info.label,        toString(info.kind),
          toString(info.group), info.ansurColumn, info.iso8559,
          info.iso7250,       info.definition,   info.isoAliases};
}

// A set's or model's own definitions, with what the catalogue knows of the same names.
std::vector<Row> rowsOf(const MeasurementSet& set) {
  std::vector<Row> rows;
  for (const MeasurementDefinition& m : set.measurements) {
    Row row{m.name, m.label, toString(m.kind()), toString(m.group), ansurColumnOf(m), {}, {}, {}, {}};
    if (const BodyMeasurementInfo* info = findBodyMeasurement(m.name)) {
      row.iso8559 = info->iso8559;
      row.iso7250 = info->iso7250;
      row.definition = info->definition;
      row.aliases = info->isoAliases;
    }
    rows.push_back(row);
  }
  return rows;
}

std::string joined(const std::vector<std::string>& items, const char* separator) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : separator) + item;
  return text;
}

std::string orDash(const std::string& text) { return text.empty() ? "-" : text; }

void printTable(const std::vector<Row>& rows, const std::string& source) {
  std::printf("%s: %zu measurements (lengths in mm)\n\n%-28s %-14s %-26s %-18s %-22s %s\n",
              source.c_str(), rows.size(), "name", "kind", "ANSUR II column", "ISO 8559-1",
              "ISO 7250-1", "label");
  for (const Row& r : rows)
    std::printf("%-28s %-14s %-26s %-18s %-22s %s\n", r.name.c_str(), r.kind.c_str(),
                orDash(r.ansurColumn).c_str(), orDash(r.iso8559).c_str(),
                orDash(r.iso7250).c_str(), r.label.c_str());
}

void printJson(const std::vector<Row>& rows, const std::string& source) {
  JsonValue doc = JsonValue::object();
  doc.set("source", source);
  doc.set("units", "mm");
  JsonValue& list = doc.set("measurements", JsonValue::array());
  for (const Row& r : rows) {
    JsonValue& e = list.push(JsonValue::object());
    e.set("name", r.name);
    e.set("label", r.label);
    e.set("kind", r.kind);
    e.set("group", r.group);
    e.set("ansurColumn", r.ansurColumn);
    e.set("iso8559", r.iso8559);
    e.set("iso7250", r.iso7250);
    JsonValue& aliases = e.set("isoAliases", JsonValue::array());
    for (const std::string& a : r.aliases) aliases.push(a);
    e.set("definition", r.definition);
  }
  std::cout << writeJson(doc) << "\n";
}

// Pipes would split a Markdown table cell.
std::string cell(const std::string& text) {
  std::string out;
  for (const char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out.empty() ? std::string("–") : out;
}

std::string code(const std::string& text) { return "`" + text + "`"; }

void printMarkdown(const std::vector<Row>& rows) {
  std::printf("| name | label | kind | ANSUR II column | ISO 8559-1 | ISO 7250-1 | also accepted | "
              "how it is taken |\n|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows)
    std::printf("| `%s` | %s | %s | %s | %s | %s | %s | %s |\n", r.name.c_str(),
                cell(r.label).c_str(), r.kind.c_str(),
                r.ansurColumn.empty() ? "–" : code(r.ansurColumn).c_str(),
                cell(r.iso8559).c_str(), cell(r.iso7250).c_str(),
                cell(joined(r.aliases, ", ")).c_str(), cell(r.definition).c_str());
}

} // namespace

int runMeasurements(int argc, char** argv) {
  CommandLine cl("mensura-cli measurements",
                 "list the measurements of the built-in catalogue, a training set or a model:\n"
                 "name, label, kind, ANSUR II column and the ISO 8559-1 / ISO 7250-1 terms, which\n"
                 "targets files (predict --measurements) accept as names too");
  cl.option("set", "DIR", "a training-set folder: its measurements (default: the catalogue)")
      .option("model", "MODEL", "a model file: its measurements")
      .flag("json", "print JSON: {\"source\":...,\"measurements\":[{\"name\":...},...]}")
      .flag("markdown", "print the Markdown table of docs/measurements.md");
  if (!cl.parse(argc, argv)) return 0;
  if (cl.given("set") && cl.given("model")) throw UsageError("give --set or --model, not both");
  if (cl.given("json") && cl.given("markdown"))
    throw UsageError("give --json or --markdown, not both");

  std::vector<Row> rows;
  std::string source = "the built-in catalogue";
  if (cl.given("set")) {
    TrainingSetLoadOptions options;
    options.loadSubjects = false;
    source = cl.text("set");
    rows = rowsOf(loadTrainingSet(source, options).measurementSet);
  } else if (cl.given("model")) {
    source = cl.text("model");
    rows = rowsOf(readModel(source).measurementSet);
  } else {
    for (const BodyMeasurementInfo& info : bodyMeasurementCatalogue())
      rows.push_back(catalogueRow(info));
  }
  if (cl.given("json"))
    printJson(rows, source);
  else if (cl.given("markdown"))
    printMarkdown(rows);
  else
    printTable(rows, source);
  return 0;
}

} // namespace mensura::cli
