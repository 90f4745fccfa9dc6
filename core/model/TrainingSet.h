#pragma once
// A registered training population in memory ("CAESAR-style"): subjects that share the
// template's topology, vertex for vertex, plus the landmarks, parts and measurement definitions
// defined on that template. Loaded and written by core/io/TrainingSetFile.

#include "core/measure/MeasurementDefinition.h"
#include "core/mesh/TriangleMesh.h"

#include <map>
#include <string>
#include <vector>

namespace mensura {

struct TrainingSubject {
  std::string id;
  Vertices vertices;                           // same row count and order as the template
  std::map<std::string, std::string> metadata; // optional: "sex", "age", ...
};

struct TrainingSet {
  std::string name;
  std::string source; // where it was read from (its manifest), for messages; empty if generated
  TriangleMesh templateMesh;    // defines the connectivity of every subject
  MeasurementSet measurementSet;
  std::vector<TrainingSubject> subjects;
};

} // namespace mensura
