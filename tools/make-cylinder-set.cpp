// Writes the analytic cylinder set of the tests (tests/core/io/CylinderSet.h) to a folder,
// the way a user would assemble one by hand: an OBJ template, subjects as ASCII PLY, binary PLY
// and OBJ, a hand-ordered manifest with metadata. tests/data/sets/cylinders is its output:
//
//   build/release/tests/core/io/make-cylinder-set tests/data/sets/cylinders
//
// and the test CylinderSetIsItsGeneratorsOutput checks that the committed copy is still
// exactly what it writes.
#include "core/io/Json.h"
#include "core/io/MeasurementSetFile.h"
#include "core/io/MeshFile.h"
#include "tests/core/io/CylinderSet.h"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>

using namespace mensura;
using mensura::test::CylinderSet;
namespace fs = std::filesystem;

namespace {

void writeCylinderSet(const fs::path& dir) {
  // Replaces an earlier copy of the set, never another folder given by mistake.
  if (fs::exists(dir) && !fs::is_empty(dir) && !fs::exists(dir / "manifest.json"))
    throw std::runtime_error(dir.string() + ": exists and is not a training set; not replaced");
  fs::remove_all(dir);
  fs::create_directories(dir / "subjects");
  writeMesh(dir / "template.obj", CylinderSet::mesh(100.0, 1000.0));
  writeMeasurementSetFile(dir / "measurements.json", CylinderSet::measurementSet());
  JsonValue manifest = JsonValue::object();
  manifest.set("format", "mensura-training-set");
  manifest.set("version", 1);
  manifest.set("name", "Analytic cylinders");
  manifest.set("description", "Capped 12-sided prisms with known measurements, for the tests");
  manifest.set("units", "mm");
  manifest.set("up", "y");
  manifest.set("front", "z");
  manifest.set("template", "template.obj");
  manifest.set("measurements", "measurements.json");
  JsonValue& subjects = manifest.set("subjects", JsonValue::array());
  const char* files[] = {"subjects/c1.ply", "subjects/c2.ply", "subjects/c3.obj"};
  for (int i = 0; i < 3; ++i) {
    const CylinderSet::Subject& s = CylinderSet::subjects[i];
    MeshWriteOptions options;
    options.binary = i == 1;
    writeMesh(dir / files[i], CylinderSet::mesh(s.radius, s.height), options);
    JsonValue& entry = subjects.push(JsonValue::object());
    entry.set("id", s.id);
    entry.set("mesh", files[i]);
    JsonValue& metadata = entry.set("metadata", JsonValue::object());
    metadata.set("sex", s.sex);
    metadata.set("age", s.age);
  }
  writeJsonFile(dir / "manifest.json", manifest);
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make-cylinder-set OUT_DIR (replaced)\n");
    return 2;
  }
  try {
    writeCylinderSet(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make-cylinder-set: %s\n", e.what());
    return 1;
  }
  return 0;
}
