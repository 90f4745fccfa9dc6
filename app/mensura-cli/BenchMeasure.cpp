// mensura-cli bench --suite measure: how long measuring a body takes, per measurement kind.
// Times Measurer::measureAll, measure / linearise / gradient over the measurements of each kind,
// and the plausibility checks' self-intersection test, on a ~30k-vertex mesh: a training set's
// own measurements on its template (or on --mesh), or, without --set, the synthetic body-like
// set on the analytic body-sized test mesh (or on --mesh).
#include "Benchmark.h"
#include "CommandLine.h"

#include "core/common/InputError.h"
#include "core/io/MeshFile.h"
#include "core/io/TrainingSetFile.h"
#include "core/measure/Measurer.h"
#include "core/measure/SyntheticMeasurementSet.h"
#include "core/mesh/AnalyticShapes.h"
#include "core/mesh/MeshIntersections.h"

#include <cstdio>
#include <memory>
#include <string>

namespace mensura::cli {

namespace {
struct Subject {
  TriangleMesh mesh;
  MeasurementSet set;
  std::string source;
};

Subject chooseSubject(const CommandLine& cl) {
  Subject s;
  if (cl.given("set")) {
    TrainingSetLoadOptions options;
    options.loadSubjects = false;
    TrainingSet training = loadTrainingSet(cl.text("set"), options);
    s.mesh = std::move(training.templateMesh);
    s.set = std::move(training.measurementSet);
    s.source = cl.text("set") + " (template)";
  }
  if (cl.given("mesh")) {
    s.source = cl.text("mesh");
    TriangleMesh read = readMesh(s.source);
    if (cl.given("set")) {
      if (read.vertexCount() != s.mesh.vertexCount())
        throw InputError(s.source, "has " + std::to_string(read.vertexCount()) +
                                       " vertices, the set's template " +
                                       std::to_string(s.mesh.vertexCount()));
      read.faces = s.mesh.faces; // the set's topology is the one measured
    }
    s.mesh = std::move(read);
  } else if (!cl.given("set")) {
    const int vertices = cl.integer("vertices");
    if (vertices < 1000 || vertices > 5'000'000)
      throw UsageError("--vertices must be between 1000 and 5000000");
    s.mesh = bodySizedTestMesh(vertices);
    s.source = "analytic body-sized test mesh";
  }
  if (!cl.given("set")) s.set = syntheticMeasurementSet(s.mesh);
  return s;
}
} // namespace

int runBenchMeasure(int argc, char** argv) {
  CommandLine cl("mensura-cli bench --suite measure",
                 "time measureAll, linearise and gradient per measurement kind");
  cl.option("set", "DIR",
            "a training-set folder: time its own measurements (default: the synthetic "
            "body-like set of 30)")
      .option("mesh", "FILE",
              "the mesh to measure (default: the set's template, or the analytic body-sized "
              "test mesh)")
      .option("vertices", "N", "vertex count of the analytic test mesh", "30000")
      .option("repeats", "N", "timed repetitions (after one warm-up); the median is reported",
              "50");
  if (!cl.parse(argc, argv)) return 0;
  const int repeats = cl.integer("repeats");
  if (repeats < 1) throw UsageError("--repeats must be at least 1");
  const Subject subject = chooseSubject(cl);
  const Vertices& vertices = subject.mesh.vertices;

  std::unique_ptr<Measurer> measurer;
  const Timing build = timeRepeated(std::max(1, repeats / 10), [&] {
    measurer = std::make_unique<Measurer>(subject.mesh.faces, subject.set);
  });
  std::printf("mesh: %s, %d vertices, %d faces; %d measurements; %d repeats, medians\n",
              subject.source.c_str(), subject.mesh.vertexCount(), subject.mesh.faceCount(),
              measurer->count(), repeats);
  std::printf("Measurer construction (topology, part slice domains): %.3f ms\n", build.medianMs);

  volatile double sink = 0;
  std::printf("\n%-14s %5s %12s %12s %12s   (ms for all measurements of the kind)\n", "kind",
              "count", "measure", "linearise", "gradient");
  for (int k = 0; k <= static_cast<int>(MeasurementKind::Height); ++k) {
    const auto kind = static_cast<MeasurementKind>(k);
    std::vector<int> indices;
    for (int i = 0; i < measurer->count(); ++i)
      if (subject.set.measurements[static_cast<std::size_t>(i)].kind() == kind)
        indices.push_back(i);
    if (indices.empty()) continue;
    const Timing measure = timeRepeated(repeats, [&] {
      for (const int i : indices)
        sink = sink + measurer->measure(i, vertices);
    });
    const Timing linearise = timeRepeated(repeats, [&] {
      for (const int i : indices)
        sink = sink + measurer->linearise(i, vertices).value;
    });
    const Timing gradient = timeRepeated(repeats, [&] {
      for (const int i : indices)
        sink = sink + static_cast<double>(measurer->gradient(i, vertices).size());
    });
    std::printf("%-14s %5zu %12.3f %12.3f %12.3f\n", toString(kind), indices.size(),
                measure.medianMs, linearise.medianMs, gradient.medianMs);
  }
  const Timing all =
      timeRepeated(repeats, [&] { sink = sink + measurer->measureAll(vertices)[0]; });
  const Timing allGradients = timeRepeated(repeats, [&] {
    for (int i = 0; i < measurer->count(); ++i)
      sink = sink + static_cast<double>(measurer->gradient(i, vertices).size());
  });
  std::printf("\nmeasureAll: %.3f ms (min %.3f, max %.3f)\n", all.medianMs, all.minMs, all.maxMs);
  std::printf("every gradient: %.3f ms (min %.3f)\n", allGradients.medianMs, allGradients.minMs);
  // The plausibility check's self-intersection test, which every guarded stage runs.
  const Timing intersections = timeRepeated(repeats, [&] {
    sink = sink + double(intersectingTriangles(vertices, subject.mesh.faces, {}, 1000).size());
  });
  std::printf("self-intersection test: %.3f ms (min %.3f)\n", intersections.medianMs,
              intersections.minMs);
  return 0;
}

} // namespace mensura::cli
