// mensura-cli bench --suite makehuman: how long importing a MakeHuman population takes (the
// generation time): importMakeHuman in memory (base mesh, measurement set, parsing
// every needed target once, morphing and measuring each subject), then writing the set.
#include "Benchmark.h"
#include "CommandLine.h"

#include "core/io/TrainingSetFile.h"
#include "core/population/makehuman/MakeHumanImporter.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

namespace mensura::cli {

int runBenchMakeHuman(int argc, char** argv) {
  CommandLine cl("mensura-cli bench --suite makehuman",
                 "time mensura-cli import-makehuman's work: importMakeHuman in memory, then the "
                 "set's write (medians)");
  cl.option("data", "DIR", "MakeHuman data folder", "../shared/data/makehuman")
      .option("subjects", "N", "subjects per import", "300")
      .option("repeats", "R", "timed runs after one warm-up", "3")
      .option("seed", "S", "seed", "1");
  if (!cl.parse(argc, argv)) return 0;
  makehuman::MakeHumanImportOptions options;
  options.dataDir = cl.text("data");
  options.subjects = cl.integer("subjects");
  options.seed = static_cast<std::uint64_t>(cl.integer("seed"));
  const int repeats = cl.integer("repeats");
  if (repeats < 1) throw UsageError("--repeats must be at least 1");

  TrainingSet set;
  makehuman::MakeHumanImportReport report;
  // CPU time as well: on a shared machine the wall clock also counts waiting for a core.
  std::vector<double> cpuMs;
  const Timing import = timeRepeated(repeats, [&] {
    const std::clock_t start = std::clock();
    set = makehuman::importMakeHuman(options, &report);
    cpuMs.push_back(1000.0 * static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC);
  });
  cpuMs.erase(cpuMs.begin()); // the warm-up run
  std::sort(cpuMs.begin(), cpuMs.end());
  const std::size_t n = cpuMs.size();
  const double cpuMedian = n % 2 ? cpuMs[n / 2] : 0.5 * (cpuMs[n / 2 - 1] + cpuMs[n / 2]);
  const std::filesystem::path out = std::filesystem::temp_directory_path() /
                                    ("mensura-bench-makehuman-" + std::to_string(::getpid()));
  const Timing write = timeRepeated(repeats, [&] { writeTrainingSet(out, set); });
  std::filesystem::remove_all(out);
  std::printf("import-makehuman, %d subjects of %d vertices, %d targets parsed:\n"
              "  import (load + morph + measure)  median %8.1f ms  (min %.1f, max %.1f, %d runs), "
              "CPU median %.1f ms\n"
              "    last run: %.1f ms loading, %.1f ms morphing and measuring\n"
              "  write (binary PLY)               median %8.1f ms  (min %.1f, max %.1f)\n",
              options.subjects, set.templateMesh.vertexCount(), report.targetsParsed,
              import.medianMs, import.minMs, import.maxMs, import.repeats, cpuMedian,
              1000.0 * report.secondsLoading, 1000.0 * report.secondsBuilding, write.medianMs,
              write.minMs, write.maxMs);
  return 0;
}

} // namespace mensura::cli
