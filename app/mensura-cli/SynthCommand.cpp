// mensura-cli synth: the built-in population as a training-set folder: the synthetic template
// deformed to subjects whose measurements are sampled from ANSUR II per sex; optionally a
// report comparing the measured population with ANSUR II.
#include "CommandLine.h"
#include "CommonOptions.h"
#include "ProgressLine.h"
#include "Subcommands.h"

#include "core/common/Limits.h"
#include "core/io/AtomicFile.h"
#include "core/io/TrainingSetFile.h"
#include "core/population/makehuman/AnsurComparison.h"
#include "core/population/synthetic/SyntheticPopulation.h"

#include <chrono>
#include <cstdio>

namespace mensura::cli {

int runSynth(int argc, char** argv) {
  CommandLine cl("mensura-cli synth",
                 "write Mensura's built-in training population: one body template (an SDF of\n"
                 "blended sections, meshed once) deformed to subjects whose measurements are\n"
                 "sampled from ANSUR II per-sex means, SDs and correlations (embedded)");
  cl.option("out", "DIR", "training-set folder to write")
      .option("subjects", "N", "number of subjects", "100")
      .option("seed", "S", "random seed (the same seed gives the same set)", "1")
      .option("sex", "mixed|male|female", "sex of the subjects; mixed alternates", "mixed")
      .option("resolution", "low|medium|high",
              "template size: low 12k, medium 48k (24k vertices), high 60k triangles", "medium")
      .option("threads", "N", "worker threads (0: one per core)", "0")
      .option("report", "FILE",
              "also write the measured population against ANSUR II per sex (Markdown)")
      .option("ansur", "DIR", "ANSUR II folder for --report", "../shared/data/ansur2")
      .flag("quiet", "print nothing but errors");
  if (!cl.parse(argc, argv)) return 0;

  synth::SyntheticOptions options;
  const std::filesystem::path out = cl.required("out");
  // A set of more subjects could not be loaded again (Limits::maxSubjects).
  options.subjects = cl.integer("subjects", 1, static_cast<int>(defaultLimits.maxSubjects));
  options.seed = seedOption(cl);
  options.sex = sexOption(cl);
  const std::string resolution = cl.text("resolution");
  if (resolution == "low")
    options.resolution = synth::Resolution::Low;
  else if (resolution == "high")
    options.resolution = synth::Resolution::High;
  else if (resolution != "medium")
    throw UsageError("--resolution must be low, medium or high, not '" + resolution + "'");
  options.threads = cl.integer("threads", 0, maxThreads);
  checkTrainingSetTarget(out); // before the work: a folder it cannot write is found at once

  const bool quiet = cl.given("quiet");
  ProgressLine progress(quiet);
  // The template is meshed first, with no count to show; the subjects then report each body.
  progress.update("meshing the template", 0, 0);
  options.progress = [&](int done, int total) { progress.update("bodies", done, total); };
  synth::SyntheticReport report;
  const TrainingSet set = synth::generateSyntheticPopulation(options, &report);
  const auto built = std::chrono::steady_clock::now();
  TrainingSetWriteOptions writeOptions;
  writeOptions.threads = options.threads;
  writeOptions.progress = [&](int done, int total) { progress.update("writing", done, total); };
  writeTrainingSet(out, set, writeOptions);
  progress.clear();
  const double writing =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - built).count();
  if (!quiet)
    std::printf("%s: %d subjects of %d vertices / %d triangles, %zu measurements\n"
                "time: %.2f s template, %.2f s subjects (%.3f s each, wall clock), %.2f s "
                "writing; worst fit error %.2f%% (%s)\n",
                out.string().c_str(), options.subjects, set.templateMesh.vertexCount(),
                set.templateMesh.faceCount(), set.measurementSet.measurements.size(),
                report.secondsTemplate, report.secondsSubjects,
                report.secondsSubjects / options.subjects, writing, 100.0 * report.worstFitError,
                report.worstFitMeasurement.c_str());

  if (cl.given("report")) {
    const std::filesystem::path reportFile = cl.text("report");
    const auto rows = makehuman::compareWithAnsur(set.measurementSet, report.measurements,
                                                  report.sexes, cl.text("ansur"));
    char header[512];
    std::snprintf(header, sizeof header,
                  "# Built-in population vs ANSUR II\n\n%d subjects, seed %llu, %s resolution "
                  "(%d vertices). Set: %s\n\n",
                  options.subjects, static_cast<unsigned long long>(options.seed),
                  synth::toString(options.resolution), set.templateMesh.vertexCount(),
                  out.string().c_str());
    writeFileAtomically(reportFile, std::string(header) + makehuman::comparisonMarkdown(rows));
    if (!quiet) std::printf("report: %s\n", reportFile.string().c_str());
  }
  return 0;
}

} // namespace mensura::cli
