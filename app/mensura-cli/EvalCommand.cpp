// mensura-cli eval: the paper's §5 experiments on a registered set (Tables 2 and 3, Fig. 8):
// protocols close, k (2, 4), real and meas, through feature analysis, the SGPLVM, our stage 1
// and our full pipeline; a JSON report, Markdown tables and, with a display, VTK charts and the
// small-training-set picture strip.
#include "CommandLine.h"
#include "CommonOptions.h"
#include "ProgressLine.h"
#include "Subcommands.h"

#include "core/common/InputError.h"
#include "core/eval/Evaluation.h"
#include "core/eval/JsonReport.h"
#include "core/eval/MarkdownReport.h"
#include "core/eval/SmallTrainingSet.h"
#include "core/io/AtomicFile.h"
#include "core/io/TrainingSetFile.h"

#ifdef MENSURA_CLI_HAS_RENDER
#include "EvalPlots.h"
#endif

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace mensura::cli {
namespace {

namespace fs = std::filesystem;
using namespace mensura::eval;

int nonNegative(const CommandLine& cl, const std::string& name) {
  const int v = cl.integer(name);
  if (v < 0) throw UsageError("--" + name + " must not be negative");
  return v;
}

void printTable(const EvaluationResult& r) {
  std::printf("%-22s", "mean error (mm)");
  for (const ProtocolRun& run : r.protocols)
    std::printf(" %10s", protocolLabel(run.protocol).c_str());
  std::printf("\n");
  for (std::size_t j = 0; j < r.methods.size(); ++j) {
    std::printf("%-22s", methodLabel(r.methods[j]));
    for (const ProtocolRun& run : r.protocols)
      std::printf(" %10.2f", summarise(run, j).meanError);
    std::printf("\n");
  }
}

} // namespace

int runEval(int argc, char** argv) {
  CommandLine cl("mensura-cli eval",
                 "reproduce the paper's experiments (section 5, Tables 2-3, Fig. 8) on a set:\n"
                 "each protocol's inputs through each method, errors in mm");
  cl.option("set", "DIR", "registered training-set folder (or its manifest.json)")
      .option("train", "N", "training subjects; 0 = every subject not held out", "0")
      .option("holdout", "M", "subjects held out as the `real` protocol's ground truth", "50")
      .option("protocols", "LIST", "close, real, meas and Mahalanobis radii k",
              "close,2,4,real,meas")
      .option("samples", "N", "inputs of close, each k and meas", "200")
      .option("methods", "LIST", "fa, sgplvm, pca (our stage 1), full (our pipeline)",
              "fa,sgplvm,pca,full")
      .option("seed", "S", "random seed: split, draws and ANSUR rows", "1")
      .option("json", "OUT.json", "write the report (its schema: docs/evaluation.md)")
      .option("markdown", "OUT.md", "write the tables (layout of the paper's Tables 2 and 3)")
      .option("plots", "DIR", "write PNG charts (and the small-set strip) here; needs a display")
      .option("ansur", "DIR", "ANSUR II folder for meas", "../shared/data/ansur2")
      .option("latent", "Q", "SGPLVM latent dimensions", "6")
      .option("sgplvm-iterations", "N", "SGPLVM training iterations (L-BFGS)", "600")
      .flag("small-set", "also run the small-training-set experiment (paper Fig. 8)")
      .option("small-typical", "N", "small set: typical bodies that train", "35")
      .option("small-atypical", "N", "small set: atypical bodies predicted", "5")
      .option("small-sex", "male|female", "small set: the sex (default: the more common one)")
      .option("threads", "N", "parallel predictions; 0 = one per core", "0")
      .flag("quiet", "print nothing but errors");
  if (!cl.parse(argc, argv)) return 0;

  EvaluationOptions options;
  try {
    options.protocols = parseProtocols(cl.text("protocols"));
    options.methods = parseMethods(cl.text("methods"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  options.trainingSubjects = nonNegative(cl, "train");
  options.heldOutSubjects = nonNegative(cl, "holdout");
  options.samples = cl.integer("samples");
  if (options.samples < 1) throw UsageError("--samples must be at least 1");
  options.seed = seedOption(cl);
  options.threads = cl.integer("threads", 0, maxThreads);
  options.ansurFolder = cl.text("ansur");
  options.sgplvm.latentDimensions = cl.integer("latent");
  if (options.sgplvm.latentDimensions < 1) throw UsageError("--latent must be at least 1");
  options.sgplvm.trainingIterations = nonNegative(cl, "sgplvm-iterations");
  const bool quiet = cl.given("quiet");
#ifndef MENSURA_CLI_HAS_RENDER
  if (cl.given("plots")) throw UsageError("--plots needs a mensura-cli built with rendering");
#endif
  for (const char* name : {"json", "markdown"})
    if (cl.given(name)) {
      const fs::path parent = fs::absolute(cl.text(name)).parent_path();
      if (!fs::is_directory(parent))
        throw InputError(cl.text(name), "its folder does not exist");
    }

  ProgressLine progress(quiet);
  TrainingSetLoadOptions load;
  load.threads = options.threads;
  load.progress = [&](int done, int total) { progress.update("loading", done, total); };
  const TrainingSet set = loadTrainingSet(cl.required("set"), load);
  progress.clear();
  if (!quiet)
    std::fprintf(stderr, "%s: %zu subjects of %d vertices, %zu measurements\n", set.name.c_str(),
                 set.subjects.size(), set.templateMesh.vertexCount(),
                 set.measurementSet.measurements.size());
  EvaluationResult result;
  try {
    result = runEvaluation(set, options, [&](const std::string& step, int done, int total) {
      progress.update(step, done, total);
    });
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  progress.finish();

  std::optional<SmallSetResult> small;
  if (cl.given("small-set")) {
    SmallSetOptions so;
    so.typical = cl.integer("small-typical");
    so.atypical = cl.integer("small-atypical");
    if (cl.given("small-sex")) so.sex = cl.text("small-sex");
    if (!so.sex.empty() && so.sex != "male" && so.sex != "female")
      throw UsageError("--small-sex must be male or female");
    so.methods.clear();
    for (const eval::Method m :
         {eval::Method::Full, eval::Method::Sgplvm, eval::Method::FeatureAnalysis})
      if (std::find(options.methods.begin(), options.methods.end(), m) != options.methods.end())
        so.methods.push_back(m);
    if (so.methods.empty()) throw UsageError("--small-set needs full, sgplvm or fa in --methods");
    so.sgplvm = options.sgplvm;
    so.threads = options.threads;
    if (!quiet) std::fprintf(stderr, "small training set ...\n");
    try {
      small = runSmallTrainingSet(set, so);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }

  std::vector<MarkdownFigure> figures;
#ifdef MENSURA_CLI_HAS_RENDER
  if (cl.given("plots")) {
    const fs::path dir = cl.text("plots");
    std::error_code error;
    fs::create_directories(dir, error);
    if (error) throw InputError(dir.string(), "cannot be created: " + error.message());
    const fs::path relativeTo =
        cl.given("markdown") ? fs::absolute(cl.text("markdown")).parent_path() : fs::current_path();
    for (const PlotFile& f : writeEvaluationPlots(result, small ? &*small : nullptr, dir))
      figures.push_back({f.caption, fs::relative(fs::absolute(f.path), relativeTo).string()});
  }
#endif
  if (cl.given("json")) writeJsonFile(cl.text("json"), evaluationJson(result));
  if (cl.given("markdown"))
    writeFileAtomically(cl.text("markdown"),
                        evaluationMarkdown(result, small ? &*small : nullptr, figures));
  if (!quiet) {
    printTable(result);
    std::printf("%.1f s (training %.1f s) on %d threads\n", result.totalSeconds,
                result.trainingSeconds, result.threads);
  }
  return 0;
}

} // namespace mensura::cli
