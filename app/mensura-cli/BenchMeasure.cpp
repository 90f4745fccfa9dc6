// mensura-cli bench --suite measure: how long measuring a body takes, per measurement kind.
// Times Measurer::measureAll, and measure / linearise / gradient over the measurements of each
// kind, on a ~30k-vertex mesh: the analytic body-sized test mesh with the synthetic body-like
// set by default, or a mesh file with that set.
#include "Benchmark.h"
#include "CommandLine.h"

#include "core/io/MeshFile.h"
#include "core/measure/Measurer.h"
#include "core/measure/SyntheticMeasurementSet.h"
#include "core/mesh/AnalyticShapes.h"

#include <cstdio>
#include <iostream>
#include <string>

namespace mensura::cli {

int runBenchMeasure(int argc, char** argv) {
  CommandLine cl("mensura-cli bench --suite measure",
                 "time measureAll, linearise and gradient per measurement kind");
  cl.option("mesh", "FILE",
            "an upright mesh to measure with the synthetic body-like set "
            "(default: the analytic body-sized test mesh)")
      .option("vertices", "N", "vertex count of the analytic test mesh", "30000")
      .option("repeats", "N", "timed repetitions (after one warm-up); the median is reported",
              "50");
  if (!cl.parse(argc, argv)) return 0;
  const int repeats = cl.integer("repeats");
  if (repeats < 1) throw UsageError("--repeats must be at least 1");

  TriangleMesh mesh;
  std::string source;
  if (cl.given("mesh")) {
    source = cl.text("mesh");
    mesh = readMesh(source);
  } else {
    const int vertices = cl.integer("vertices");
    if (vertices < 1000 || vertices > 5'000'000)
      throw UsageError("--vertices must be between 1000 and 5000000");
    mesh = bodySizedTestMesh(vertices);
    source = "analytic body-sized test mesh";
  }
  const MeasurementSet set = syntheticMeasurementSet(mesh);

  std::unique_ptr<Measurer> measurer;
  const Timing build = timeRepeated(
      std::max(1, repeats / 10), [&] { measurer = std::make_unique<Measurer>(mesh.faces, set); });
  std::printf("mesh: %s, %d vertices, %d faces; %d measurements; %d repeats, medians\n",
              source.c_str(), mesh.vertexCount(), mesh.faceCount(), measurer->count(), repeats);
  std::printf("Measurer construction (topology, part slice domains): %.3f ms\n", build.medianMs);

  volatile double sink = 0;
  std::printf("\n%-14s %5s %12s %12s %12s   (ms for all measurements of the kind)\n", "kind",
              "count", "measure", "linearise", "gradient");
  for (int k = 0; k <= static_cast<int>(MeasurementKind::Height); ++k) {
    const auto kind = static_cast<MeasurementKind>(k);
    std::vector<int> indices;
    for (int i = 0; i < measurer->count(); ++i)
      if (set.measurements[static_cast<std::size_t>(i)].kind() == kind) indices.push_back(i);
    if (indices.empty()) continue;
    const Timing measure = timeRepeated(repeats, [&] {
      for (const int i : indices)
        sink = sink + measurer->measure(i, mesh.vertices);
    });
    const Timing linearise = timeRepeated(repeats, [&] {
      for (const int i : indices)
        sink = sink + measurer->linearise(i, mesh.vertices).value;
    });
    const Timing gradient = timeRepeated(repeats, [&] {
      for (const int i : indices)
        sink = sink + static_cast<double>(measurer->gradient(i, mesh.vertices).size());
    });
    std::printf("%-14s %5zu %12.3f %12.3f %12.3f\n", toString(kind), indices.size(),
                measure.medianMs, linearise.medianMs, gradient.medianMs);
  }
  const Timing all =
      timeRepeated(repeats, [&] { sink = sink + measurer->measureAll(mesh.vertices)[0]; });
  const Timing allGradients = timeRepeated(repeats, [&] {
    for (int i = 0; i < measurer->count(); ++i)
      sink = sink + static_cast<double>(measurer->gradient(i, mesh.vertices).size());
  });
  std::printf("\nmeasureAll: %.3f ms (min %.3f, max %.3f)\n", all.medianMs, all.minMs, all.maxMs);
  std::printf("every gradient: %.3f ms\n", allGradients.medianMs);
  return 0;
}

} // namespace mensura::cli
