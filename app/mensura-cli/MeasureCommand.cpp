// mensura-cli measure: every measurement of a training set on one mesh of that set's topology,
// or one ad-hoc circumference on any mesh. A readable table by default; with --json exactly
//   {"units":"mm","measurements":{"<name>":<value>,...}}
// (a value that is not finite, e.g. of a degenerate mesh, is written as null and reported on
// stderr).
#include "CommandLine.h"
#include "MeshInput.h"
#include "Subcommands.h"

#include "core/common/InputError.h"
#include "core/io/Json.h"
#include "core/io/MeshFile.h"
#include "core/io/TrainingSetFile.h"
#include "core/measure/Circumference.h"
#include "core/measure/Measurer.h"
#include "core/population/BodySize.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace mensura::cli {
namespace {

struct Row {
  std::string name;
  double value;
  std::string kind;
  std::string label;
};

// "PX,PY,PZ,NX,NY,NZ" -> point and normal.
std::pair<Eigen::Vector3d, Eigen::Vector3d> parsePlane(const std::string& text) {
  std::vector<double> numbers;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    double value = 0.0;
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), value);
    if (item.empty() || error != std::errc{} || end != item.data() + item.size() ||
        !std::isfinite(value))
      throw UsageError("--circumference needs six numbers PX,PY,PZ,NX,NY,NZ; '" + item +
                       "' is not a number");
    numbers.push_back(value);
  }
  if (numbers.size() != 6 || (!text.empty() && text.back() == ','))
    throw UsageError("--circumference needs six numbers PX,PY,PZ,NX,NY,NZ, not '" + text + "'");
  const Eigen::Vector3d point(numbers[0], numbers[1], numbers[2]);
  const Eigen::Vector3d normal(numbers[3], numbers[4], numbers[5]);
  if (!(normal.norm() > 0)) throw UsageError("--circumference: the normal NX,NY,NZ is zero");
  return {point, normal};
}

std::vector<Row> measureWithSet(const std::string& setDir, const std::string& meshFile) {
  TrainingSetLoadOptions options;
  options.loadSubjects = false;
  const TrainingSet set = loadTrainingSet(setDir, options);
  requirePlausibleBodySize(setDir, "the template", set.templateMesh.vertices,
                           set.measurementSet.up);
  MeshReadReport report;
  const TriangleMesh mesh = readMesh(meshFile, {}, &report);
  requireTemplateTopology(meshFile, mesh, set.templateMesh, "the template of " + setDir);
  printMeshWarnings("measure", meshFile, report);
  requirePlausibleBodySize(meshFile, "the mesh", mesh.vertices, set.measurementSet.up);
  const Measurer measurer(set.templateMesh.faces, set.measurementSet);
  const Eigen::VectorXd values = measurer.measureAll(mesh.vertices);
  std::vector<Row> rows;
  for (int i = 0; i < measurer.count(); ++i) {
    const MeasurementDefinition& m = set.measurementSet.measurements[static_cast<std::size_t>(i)];
    rows.push_back({m.name, values[i], toString(m.kind()), m.label});
  }
  return rows;
}

std::vector<Row> measureAdHoc(const std::string& meshFile, const std::string& planeText) {
  const auto [point, normal] = parsePlane(planeText);
  MeshReadReport report;
  const TriangleMesh mesh = readMesh(meshFile, {}, &report);
  try {
    const AdHocCircumference c = measureCircumference(mesh, point, normal);
    printMeshWarnings("measure", meshFile, report);
    const std::string label = "hull of " + std::to_string(c.corners.size()) + " points, " +
                              (c.closedChain ? "closed" : "open") + " chain, " +
                              std::to_string(c.chainCount) + " in the slice";
    return {{"circumference", c.perimeter, "circumference", label}};
  } catch (const std::invalid_argument& e) {
    throw InputError(meshFile, e.what()); // e.g. the plane misses the mesh
  }
}

void printTable(const std::vector<Row>& rows, const std::string& title) {
  std::printf("%s\n\n%-28s %14s  %-14s %s\n", title.c_str(), "measurement", "value (mm)", "kind",
              "label");
  for (const Row& r : rows) {
    if (std::isfinite(r.value))
      std::printf("%-28s %14.3f  %-14s %s\n", r.name.c_str(), r.value, r.kind.c_str(),
                  r.label.c_str());
    else
      std::printf("%-28s %14s  %-14s %s\n", r.name.c_str(), "n/a", r.kind.c_str(), r.label.c_str());
  }
}

void printJson(const std::vector<Row>& rows) {
  JsonValue doc = JsonValue::object();
  doc.set("units", "mm");
  JsonValue& measurements = doc.set("measurements", JsonValue::object());
  for (const Row& r : rows)
    measurements.set(r.name, std::isfinite(r.value) ? JsonValue(r.value) : JsonValue());
  std::cout << writeJson(doc, JsonStyle::Compact) << "\n";
}

} // namespace

int runMeasure(int argc, char** argv) {
  CommandLine cl("mensura-cli measure",
                 "measure a mesh with every measurement of a training set (--set), or one ad-hoc\n"
                 "circumference on any mesh (--circumference); lengths in mm");
  cl.option("set", "DIR", "training-set folder (or its manifest.json) whose measurements to take")
      .option("mesh", "FILE",
              "mesh to measure (.obj, .ply, .off, .stl); with --set it must have the set's "
              "topology")
      .option("circumference", "PX,PY,PZ,NX,NY,NZ",
              "instead of --set: the convex-hull perimeter of the slice of the whole mesh by the "
              "plane through point P with normal N, taking the chain nearest P")
      .flag("json", "print {\"units\":\"mm\",\"measurements\":{\"<name>\":<value>,...}}");
  if (!cl.parse(argc, argv)) return 0;
  const std::string meshFile = cl.required("mesh");
  if (cl.given("set") == cl.given("circumference"))
    throw UsageError("give either --set DIR or --circumference PX,PY,PZ,NX,NY,NZ (see "
                     "mensura-cli measure --help)");

  const std::vector<Row> rows = cl.given("set") ? measureWithSet(cl.text("set"), meshFile)
                                                : measureAdHoc(meshFile, cl.text("circumference"));
  for (const Row& r : rows)
    if (!std::isfinite(r.value))
      std::cerr << "mensura-cli measure: warning: " << meshFile << ": measurement \"" << r.name
                << "\" is not a finite number\n";
  if (cl.given("json"))
    printJson(rows);
  else
    printTable(rows, meshFile + ": " + std::to_string(rows.size()) + " measurement" +
                         (rows.size() == 1 ? "" : "s") +
                         (cl.given("set") ? " of " + cl.text("set") : std::string()));
  return 0;
}

} // namespace mensura::cli
