// mensura-cli predict: a body from measurements (paper §3.3-§4) with a trained model.
//   --measurements M.json            {"units":"mm","values":{"stature":1755,...}}
//   --csv FILE --row N               one ANSUR II style row, through the ANSUR column mapping
//   --csv FILE --all --out-dir DIR   every row, in parallel over the cores
// --report R.json: the prediction report of core/io/PredictionReport.h (per measurement the
// target and its source, the value after each stage, the error; per stage its time and
// iterations; the plausibility and the Mahalanobis distance).
#include "CommandLine.h"
#include "CommonOptions.h"
#include "ExportFlags.h"
#include "PredictionOptions.h"
#include "ProgressLine.h"
#include "Subcommands.h"

#include "core/common/InputError.h"
#include "core/common/ParallelFor.h"
#include "core/fit/PredictionParameterTable.h"
#include "core/fit/Predictor.h"
#include "core/io/CsvTable.h"
#include "core/io/Json.h"
#include "core/io/MeasurementTargetsFile.h"
#include "core/io/MeshExport.h"
#include "core/io/ModelFile.h"
#include "core/io/PredictionReport.h"
#include "core/io/UniqueFileNames.h"
#include "core/model/TargetContradictions.h"
#include "core/population/BuiltInPopulation.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <system_error>

namespace mensura::cli {
namespace {

namespace fs = std::filesystem;

void printSummary(const Model& model, const PredictionParameters& p, const PredictionResult& r) {
  std::printf("%-30s %10s %10s %10s %10s %9s\n", "measurement", "target", "fa", "stage 1",
              "final", "error");
  for (std::size_t i = 0; i < r.measurements.size(); ++i) {
    const MeasurementOutcome& o = r.measurements[i];
    std::printf("%-30s %10.2f%s %10.2f %10.2f %10.3f", model.measurementSet.measurements[i].name.c_str(),
                o.target, o.inferred ? "*" : " ", o.afterFeatureAnalysis, o.afterStage1,
                o.achieved);
    if (o.inferred) std::printf(" %9s\n", "inferred");
    else std::printf(" %9.4f\n", o.error());
  }
  std::printf("* inferred, not a target: the value follows from the given measurements, so it "
              "has no error\nfeature analysis %.1f ms, stage 1 %.1f ms "
              "(%d iterations), stage 2 %.1f ms (%d iterations); Mahalanobis distance %.2f\n",
              r.featureAnalysis.milliseconds, r.stage1.milliseconds, r.stage1.iterations,
              r.stage2.milliseconds, r.stage2.iterations, r.mahalanobis);
  for (const auto& [name, stage] : {std::pair{"feature analysis", &r.featureAnalysis},
                                    std::pair{"stage 1", &r.stage1}, std::pair{"stage 2", &r.stage2}})
    if (stage->rejected) std::printf("%s not kept: %s\n", name, stage->rejectedBecause.c_str());
  if (!r.stage1.retriedBecause.empty()) std::printf("stage 1: %s\n", r.stage1.retriedBecause.c_str());
  // Targets no body meets together, once per reason: what was fitted instead.
  for (std::size_t i = 0; i < r.adjustedTargets.size(); ++i) {
    const std::string& reason = r.adjustedTargets[i].reason;
    if (i > 0 && r.adjustedTargets[i - 1].reason == reason) continue;
    std::printf("targets contradict: %s; fitted instead:", reason.c_str());
    for (std::size_t j = i; j < r.adjustedTargets.size() && r.adjustedTargets[j].reason == reason; ++j)
      std::printf("%s %s %.1f (not %.1f)", j > i ? "," : "",
                  model.measurementSet.measurements[std::size_t(r.adjustedTargets[j].measurement)].name.c_str(),
                  r.adjustedTargets[j].fitted, r.adjustedTargets[j].given);
    std::printf("\n");
  }
  if (r.stage2.lambda > 0 && !r.stage2.rejected && r.stage2.lambda != p.lambda)
    std::printf("stage 2 kept with lambda %.2f: lambda %.2f made the body implausible\n",
                r.stage2.lambda, p.lambda);
  if (!r.plausibility.checks.empty()) {
    const std::vector<std::string> failures = r.plausibility.failures();
    std::string text;
    for (const std::string& f : failures)
      text += (text.empty() ? "" : "; ") + f;
    std::printf("body: %s\n", failures.empty() ? "plausible (every check passed)"
                                               : ("NOT plausible: " + text).c_str());
  }
}

// Which model predicts a body: --model's, else the built-in model of the body's sex (--sex,
// else the CSV row's Gender or the targets file's "sex", else mixed), made and cached on first
// use. A model of one sex given a body of the other still predicts, but says so once.
class ModelChoice {
public:
  explicit ModelChoice(const CommandLine& cl) : quiet_(cl.given("quiet")) {
    if (cl.given("sex")) sexOption_ = sexOption(cl);
    if (cl.given("model")) given_ = std::make_shared<const Model>(readModel(cl.text("model")));
  }

  // bodySex: in, "female", "male", "mixed" or "" (not known). Not thread-safe.
  std::shared_ptr<const Model> modelFor(const std::string& bodySex) {
    const std::string sex = sexOption_ ? toString(*sexOption_) : bodySex;
    if (given_) {
      if ((sex == "female" || sex == "male") && (given_->sex == "female" || given_->sex == "male") &&
          sex != given_->sex && mismatches_++ == 0)
        std::fprintf(stderr,
                     "mensura-cli predict: warning: a %s body goes through '%s', a model of %s "
                     "bodies; leave --model out to use the built-in model of its sex\n",
                     sex.c_str(), given_->name.c_str(), given_->sex.c_str());
      return given_;
    }
    const synth::SexMix mix = sexMixFromString(sex).value_or(synth::SexMix::Mixed);
    std::shared_ptr<const Model>& model = builtIn_[mix];
    if (!model) model = loadBuiltIn(mix);
    return model;
  }

  // The sex of a CSV row's body (sexOfCsvRow). A Gender cell that is neither is an error only
  // when it would choose the model.
  std::string bodySexOf(const CsvTable& table, std::size_t row) const {
    try {
      return sexOfCsvRow(table, row);
    } catch (const InputError&) {
      if (!given_ && !sexOption_) throw;
      return "";
    }
  }

private:
  std::shared_ptr<const Model> loadBuiltIn(synth::SexMix sex) const {
    const fs::path cache = defaultModelCacheDirectory();
    const fs::path file = cache.empty() ? fs::path() : builtInModelCacheFile(cache, sex);
    std::error_code error;
    if (!quiet_ && (file.empty() || !fs::exists(file, error)))
      std::fprintf(stderr,
                   "mensura-cli predict: making the built-in %s model (a few minutes, once; "
                   "cached in %s)\n",
                   toString(sex), cache.empty() ? "no folder: HOME is not set" : cache.c_str());
    ProgressLine progress(quiet_);
    auto model = builtInModel(sex, cache, [&](const std::string& step, int done, int total) {
      progress.update(step, done, total);
    });
    progress.clear();
    if (!quiet_) std::fprintf(stderr, "mensura-cli predict: the built-in %s model\n", toString(sex));
    return model;
  }

  bool quiet_;
  std::optional<synth::SexMix> sexOption_;
  std::shared_ptr<const Model> given_;
  std::map<synth::SexMix, std::shared_ptr<const Model>> builtIn_;
  int mismatches_ = 0;
};

// Warns on stderr about targets that cannot be one person's (core/model/TargetContradictions);
// the prediction goes on, and the report lists them. found: in, not empty.
void warnAboutContradictions(const Model& model, const Targets& targets,
                             const std::vector<TargetContradiction>& found,
                             const std::string& source) {
  std::fprintf(stderr,
               "mensura-cli predict: warning: %s: the targets contradict each other (%zu "
               "pair(s)), e.g. %s; the body cannot meet them all\n",
               source.c_str(), found.size(), found.front().describe(model, targets).c_str());
}

BodyAxes axesOf(const Model& model) {
  return {model.measurementSet.up, model.measurementSet.front};
}

// One file name per row, from its subjectid (else "row-N"): safe, and never two alike, so no
// body replaces another. Rows whose name had to be suffixed are reported on stderr.
std::vector<std::string> bodyFileNames(const CsvTable& table, const std::string& format) {
  const auto idColumn = table.findColumn("subjectid");
  UniqueFileNames names;
  std::vector<std::string> files;
  std::size_t suffixed = 0;
  std::string first;
  for (std::size_t row = 0; row < table.rowCount(); ++row) {
    std::string id = idColumn ? table.cell(row, *idColumn) : std::string();
    if (id.find_first_not_of(" \t.") == std::string::npos) id = "row-" + std::to_string(row + 1);
    bool renamed = false;
    files.push_back(names.add(id, &renamed) + "." + format);
    if (!renamed) continue;
    if (suffixed++ == 0)
      first = "row " + std::to_string(row + 1) + " (line " + std::to_string(table.line(row)) +
              ") is written as " + files.back();
  }
  if (suffixed > 0)
    std::fprintf(stderr,
                 "mensura-cli predict: warning: %s: %zu row(s) have a subject id that gives the "
                 "file name of an earlier row (the same id, or the same once characters other "
                 "than letters, digits, '-', '_' and '.' are replaced); they get a suffix, e.g. "
                 "%s\n",
                 table.source().c_str(), suffixed, first.c_str());
  return files;
}

int predictAll(const CommandLine& cl, ModelChoice& models, const PredictionParameters& p) {
  const std::string format = cl.text("format");
  if (format == "off" || !isWritableMesh("body." + format))
    throw UsageError("--format must be ply, obj, stl or glb, not '" + format + "'");
  const ExportOptions exporting = exportOptions(cl);
  const int threadsAsked = cl.integer("threads", 0, maxThreads);
  const CsvTable table = CsvTable::read(cl.required("csv"));
  const std::size_t rows = table.rowCount();
  // Read every row first, so a bad cell stops the run before any work.
  std::vector<std::shared_ptr<const Model>> rowModels;
  std::vector<Targets> targets;
  std::size_t contradicting = 0;
  for (std::size_t row = 0; row < rows; ++row) {
    rowModels.push_back(models.modelFor(models.bodySexOf(table, row)));
    const Model& model = *rowModels.back();
    if (row == 0) requireMeasurementColumns(table, model.measurementSet);
    targets.push_back(
        targetsFromCsvRow(table, row, model.measurementSet, &model.measurementStatistics));
    const std::vector<TargetContradiction> found = findTargetContradictions(model, targets.back());
    if (!found.empty() && contradicting++ == 0)
      warnAboutContradictions(model, targets.back(), found,
                              table.source() + " row " + std::to_string(row + 1));
  }
  if (contradicting > 1)
    std::fprintf(stderr, "mensura-cli predict: warning: %s: %zu rows have contradicting targets\n",
                 table.source().c_str(), contradicting);
  const std::vector<std::string> files = bodyFileNames(table, format);
  const fs::path dir = cl.required("out-dir");
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) throw InputError(dir.string(), "cannot be created: " + error.message());
  resolveExportSpace(dir, *meshFormatOf("body." + format), exporting); // glTF: metres, +Y

  std::map<const Model*, Predictor> predictors; // stage 2 factorises once, on first use
  for (const auto& model : rowModels)
    if (!predictors.contains(model.get())) predictors.emplace(model.get(), Predictor(model, false));
  std::vector<JsonValue> reports(rows);
  std::atomic<std::size_t> written{0};
  ProgressLine progress(cl.given("quiet"));
  const auto predictRow = [&](int i) {
    const auto row = std::size_t(i);
    const Model& model = *rowModels[row];
    const PredictionResult r = predictors.at(&model).predict(targets[row], p);
    exportMesh(dir / files[row], {r.vertices, model.faces}, axesOf(model), exporting);
    ++written;
    reports[row] = predictionReportToJson(model, p, r, table.source() + " row " + std::to_string(row + 1));
    reports[row].set("mesh", (dir / files[row]).string());
  };
  try {
    // Every row is tried, so that one bad row still leaves the others' bodies.
    ParallelOptions parallel;
    parallel.threads = threadsAsked;
    parallel.progress = [&](int done, int total) { progress.update("bodies", done, total); };
    parallelFor(int(rows), predictRow, parallel);
  } catch (...) {
    progress.clear();
    if (written > 0)
      std::fprintf(stderr, "mensura-cli predict: %zu of %zu bodies were written to %s\n",
                   written.load(), rows, dir.string().c_str());
    throw;
  }
  progress.clear();
  if (cl.given("report")) writeJsonFile(cl.text("report"), JsonValue(JsonValue::Array(reports)));
  if (!cl.given("quiet"))
    std::printf("wrote %zu bodies to %s\n", written.load(), dir.string().c_str());
  return 0;
}

} // namespace

int runPredict(int argc, char** argv) {
  CommandLine cl("mensura-cli predict",
                 "predict a body with the given measurements (feature analysis, then the two\n"
                 "refinement stages of Wuhrer & Shu); unset measurements are inferred");
  cl.option("model", "MODEL",
            "model file from mensura-cli train; without it, the built-in model of the body's sex")
      .option("sex", "female|male|mixed",
              "the built-in model to use; default: the CSV row's Gender, else the targets "
              "file's \"sex\", else mixed")
      .option("measurements", "M.json", "{\"units\":\"mm\",\"values\":{\"stature\":1755,...}}")
      .option("csv", "FILE", "instead of --measurements: an ANSUR II style CSV (mm)")
      .option("row", "N", "with --csv: the data row to use, 1 = the first after the header")
      .flag("all", "with --csv: predict every row (needs --out-dir)")
      .option("out", "BODY", "mesh to write: .obj, .ply, .stl (binary) or .glb (glTF 2.0)")
      .option("out-dir", "DIR", "with --all: folder for one mesh per row (named by subjectid)")
      .option("format", "ply|obj|stl|glb", "with --all: mesh format", "ply")
      .option("report", "R.json", "write the per-measurement and per-stage report")
      .option("threads", "N", "with --all: parallel predictions; 0 = one per core", "0")
      .flag("quiet", "print nothing but errors");
  addPredictionOptions(cl);
  addExportFlags(cl);
  if (!cl.parse(argc, argv)) return 0;
  const PredictionParameters p = predictionParametersFrom(cl);
  const bool fromJson = cl.given("measurements"), fromCsv = cl.given("csv");
  if (fromJson == fromCsv) throw UsageError("give either --measurements or --csv");
  if (fromCsv && cl.given("row") == cl.given("all"))
    throw UsageError("with --csv give either --row N or --all");
  if (fromJson && (cl.given("row") || cl.given("all")))
    throw UsageError("--row and --all go with --csv");
  if (cl.given("all") && !cl.given("out-dir")) throw UsageError("--all needs --out-dir DIR");
  if (!cl.given("all") && !cl.given("out"))
    throw UsageError("--out BODY.obj|.ply|.stl|.glb is required");
  if (cl.given("out") && !isWritableMesh(cl.text("out")))
    throw UsageError(std::string("--out must end in ") + writableMeshExtensions + ", not '" +
                     cl.text("out") + "'");
  const ExportOptions exporting = exportOptions(cl);
  if (cl.given("out")) // before the model loads: glTF is metres and +Y
    resolveExportSpace(cl.text("out"), *meshFormatOf(cl.text("out")), exporting);

  ModelChoice models(cl);
  if (cl.given("all")) return predictAll(cl, models, p);

  Targets targets;
  std::string source;
  std::shared_ptr<const Model> model;
  if (fromJson) {
    source = cl.text("measurements");
    const JsonDocument doc = readJsonFile(source);
    model = models.modelFor(sexOfTargets(doc));
    targets = parseMeasurementTargets(doc, model->measurementSet, &model->measurementStatistics);
  } else {
    const CsvTable table = CsvTable::read(cl.text("csv"));
    const int row = cl.integer("row");
    if (row < 1) throw UsageError("--row counts from 1 (the first row after the header)");
    const bool inTable = std::size_t(row) <= table.rowCount(); // else targetsFromCsvRow says so
    model = models.modelFor(inTable ? models.bodySexOf(table, std::size_t(row - 1)) : "");
    requireMeasurementColumns(table, model->measurementSet);
    targets = targetsFromCsvRow(table, std::size_t(row - 1), model->measurementSet,
                                &model->measurementStatistics);
    source = table.source() + " row " + std::to_string(row);
  }
  if (std::none_of(targets.begin(), targets.end(), [](const auto& t) { return t.has_value(); }))
    std::fprintf(stderr, "mensura-cli predict: no measurement given; predicting the mean body\n");
  if (const auto found = findTargetContradictions(*model, targets); !found.empty())
    warnAboutContradictions(*model, targets, found, source);

  const PredictionResult r =
      Predictor(model, false).predict(targets, p); // stage 2 factorises on first use
  exportMesh(cl.text("out"), {r.vertices, model->faces}, axesOf(*model), exporting);
  if (cl.given("report")) writeJsonFile(cl.text("report"), predictionReportToJson(*model, p, r, source));
  if (!cl.given("quiet")) printSummary(*model, p, r);
  return 0;
}

} // namespace mensura::cli
