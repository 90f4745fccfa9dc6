// mensura-cli train: measure a registered training set, build its PCA shape space and feature
// analysis (paper §3.2) and save the model file that `predict` and the designer load.
#include "CommandLine.h"
#include "ProgressLine.h"
#include "Subcommands.h"

#include "core/io/ModelFile.h"
#include "core/io/TrainingSetFile.h"
#include "core/model/Training.h"
#include "core/population/BodySize.h"

#include <chrono>
#include <filesystem>
#include <string_view>
#include <cstdio>
#include <iostream>

namespace mensura::cli {
namespace {

// The model must not replace a file of the set it is trained on (the manifest, the template,
// the measurements or a subject), whatever path or link names it.
void refuseOutputAmongInputs(const std::filesystem::path& out, const TrainingSetManifest& set) {
  std::error_code error;
  if (!std::filesystem::exists(out, error)) return;
  const auto check = [&](const std::filesystem::path& input, const std::string& what) {
    if (std::filesystem::equivalent(out, input, error))
      throw UsageError("--out " + out.string() + " is " + what + " of the training set (" +
                       input.string() + "); write the model to another file");
  };
  check(set.manifestFile, "the manifest");
  check(set.templateFile, "the template");
  check(set.measurementsFile, "the measurement definitions");
  for (const TrainingSetManifest::Subject& subject : set.subjects)
    check(subject.mesh, "the mesh of subject \"" + subject.id + "\"");
}

} // namespace

int runTrain(int argc, char** argv) {
  CommandLine cl("mensura-cli train",
                 "build a model (PCA shape space + feature analysis) from a registered training set");
  cl.option("set", "DIR", "training-set folder (or its manifest.json)")
      .option("out", "MODEL", "model file to write (.mensura-model)")
      .option("variance", "SHARE",
              "share of the shape variance the PCA keeps, in (0, 1]; 1 keeps every component "
              "that carries variance",
              "1")
      .option("threads", "N", "threads for loading and measuring; 0 = one per core", "0")
      .flag("quiet", "print nothing but errors");
  if (!cl.parse(argc, argv)) return 0;
  const std::string setDir = cl.required("set");
  const std::string out = cl.required("out");
  TrainingOptions options;
  options.varianceShare = cl.number("variance");
  if (!(options.varianceShare > 0.0 && options.varianceShare <= 1.0))
    throw UsageError("--variance must be in (0, 1], not " + cl.text("variance"));
  options.threads = cl.integer("threads", 0, maxThreads);
  const bool quiet = cl.given("quiet");
  if (!std::string_view(out).ends_with(modelFileExtension))
    throw UsageError("--out must end in " + std::string(modelFileExtension) + ", not '" + out + "'");
  refuseOutputAmongInputs(out, readTrainingSetManifest(setDir));

  const auto start = std::chrono::steady_clock::now();
  ProgressLine progress(quiet);
  TrainingSetLoadOptions load;
  load.threads = options.threads;
  load.progress = [&](int done, int total) { progress.update("loading", done, total); };
  const TrainingSet set = loadTrainingSet(setDir, load);
  progress.clear();
  requirePlausibleBodySizes(setDir, set);
  if (!quiet)
    std::printf("loaded %s: %zu subjects, %d vertices, %zu measurements\n", set.name.c_str(),
                set.subjects.size(), set.templateMesh.vertexCount(),
                set.measurementSet.measurements.size());
  const Model model = trainModel(set, options, [&](const std::string& step, int done, int total) {
    progress.update(step, done, total);
    if (done < total) return;
    progress.clear(); // stdout says it instead
    if (!quiet) std::printf("  %s done\n", step.c_str());
  });
  writeModel(out, model);
  if (!quiet) {
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("wrote %s: %d PCA components (sd %.3g .. %.3g), feature-analysis ridge %.3g, "
                "%.1f s\n",
                out.c_str(), model.componentCount(), model.shapeSpace.sd(0),
                model.shapeSpace.sd(model.componentCount() - 1), model.featureAnalysis.ridge,
                seconds);
  }
  return 0;
}

} // namespace mensura::cli
