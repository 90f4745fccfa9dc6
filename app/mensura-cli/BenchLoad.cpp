// mensura-cli bench --suite load: how long loading a registered training set takes (300
// subjects of 30k vertices should take seconds, not minutes). Times loadTrainingSet on a
// given set, or on a synthetic set it writes first: smoothly perturbed copies of the closed,
// body-sized test mesh, with the synthetic body-like measurement set, as binary PLY.
#include "Benchmark.h"
#include "CommandLine.h"

#include "core/io/TrainingSetFile.h"
#include "core/measure/SyntheticMeasurementSet.h"
#include "core/mesh/AnalyticShapes.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <thread>

namespace mensura::cli {
namespace {

namespace fs = std::filesystem;

// Subject i: the template widened, heightened and waisted by smooth, seeded random amounts, so
// that every subject differs everywhere (as registered scans do) and stays closed.
Vertices perturbed(const Vertices& base, int i) {
  std::mt19937 random(static_cast<unsigned>(1000 + i));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double height = base.col(1).maxCoeff() - base.col(1).minCoeff();
  const double stretch = 1.0 + 0.08 * u(random), widen = 1.0 + 0.15 * u(random);
  const double wave = 0.05 * u(random), phase = M_PI * u(random), tilt = 0.03 * u(random);
  Vertices v = base;
  for (Eigen::Index r = 0; r < v.rows(); ++r) {
    const double t = v(r, 1) / height;
    const double radial = widen * (1.0 + wave * std::sin(2 * M_PI * t + phase));
    v(r, 0) *= radial * (1.0 + tilt);
    v(r, 2) *= radial * (1.0 - tilt);
    v(r, 1) *= stretch;
  }
  return v;
}

TrainingSet syntheticSet(int subjects, int vertices) {
  TrainingSet set;
  set.name = "Synthetic load benchmark";
  set.templateMesh = bodySizedTestMesh(vertices);
  set.measurementSet = syntheticMeasurementSet(set.templateMesh);
  set.subjects.reserve(static_cast<std::size_t>(subjects));
  for (int i = 0; i < subjects; ++i)
    set.subjects.push_back({std::string("s").append(std::to_string(i)),
                            perturbed(set.templateMesh.vertices, i),
                            {{"index", std::to_string(i)}}});
  return set;
}

// Removes the temporary set however the benchmark ends.
struct TemporaryFolder {
  fs::path path;
  bool keep = false;
  ~TemporaryFolder() {
    std::error_code ignored;
    if (!keep && !path.empty()) fs::remove_all(path, ignored);
  }
};

std::uintmax_t folderBytes(const fs::path& dir) {
  std::uintmax_t bytes = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file()) bytes += entry.file_size();
  return bytes;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

int runBenchLoad(int argc, char** argv) {
  CommandLine cl("mensura-cli bench --suite load",
                 "time loading a registered training set (median of --repeats loads)");
  cl.option("set", "DIR", "the training set to load (default: write a synthetic one first)")
      .option("subjects", "N", "synthetic set: number of subjects", "300")
      .option("vertices", "N", "synthetic set: vertices per mesh (about)", "30000")
      .option("out", "DIR",
              "synthetic set: write it here and keep it (default: a temporary folder)")
      .option("threads", "N", "loader threads; 0 = one per core", "0")
      .option("repeats", "N", "timed loads (after one warm-up load); the median is reported", "5");
  if (!cl.parse(argc, argv)) return 0;
  const int repeats = cl.integer("repeats");
  const int threads = cl.integer("threads", 0, maxThreads);
  if (repeats < 1) throw UsageError("--repeats must be at least 1");

  TemporaryFolder temporary;
  fs::path dir;
  if (cl.given("set")) {
    dir = cl.text("set");
  } else {
    const int subjects = cl.integer("subjects");
    const int vertices = cl.integer("vertices");
    if (subjects < 1 || subjects > 20'000) throw UsageError("--subjects must be 1 to 20000");
    if (vertices < 1000 || vertices > 5'000'000)
      throw UsageError("--vertices must be 1000 to 5000000");
    if (cl.given("out")) {
      dir = cl.text("out");
    } else {
      dir = fs::temp_directory_path() /
            ("mensura-bench-load-" + std::to_string(std::random_device{}()));
      temporary.path = dir;
    }
    const auto start = std::chrono::steady_clock::now();
    const TrainingSet set = syntheticSet(subjects, vertices);
    const double generated = secondsSince(start);
    TrainingSetWriteOptions write;
    write.threads = threads;
    writeTrainingSet(dir, set, write);
    std::printf("synthetic set: %d subjects x %d vertices, %d faces, %zu measurements; generated "
                "in %.2f s, written (binary PLY) in %.2f s to %s\n",
                subjects, set.templateMesh.vertexCount(), set.templateMesh.faceCount(),
                set.measurementSet.measurements.size(), generated, secondsSince(start) - generated,
                dir.string().c_str());
  }

  TrainingSetLoadOptions options;
  options.threads = threads;
  TrainingSet loaded;
  const Timing timing = timeRepeated(repeats, [&] { loaded = loadTrainingSet(dir, options); });
  const double megabytes = static_cast<double>(folderBytes(dir)) / 1e6;
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  std::printf("load %s: %zu subjects x %d vertices, %.0f MB on disk\n", dir.string().c_str(),
              loaded.subjects.size(), loaded.templateMesh.vertexCount(), megabytes);
  std::printf("median %.1f ms (min %.1f, max %.1f) over %d loads, %d threads, warm file cache; "
              "%.2f ms per subject, %.0f MB/s\n",
              timing.medianMs, timing.minMs, timing.maxMs, timing.repeats,
              threads > 0 ? threads : cores,
              timing.medianMs / std::max<std::size_t>(1, loaded.subjects.size()),
              megabytes / (timing.medianMs / 1000.0));
  if (cl.given("out")) temporary.keep = true;
  return 0;
}

} // namespace mensura::cli
