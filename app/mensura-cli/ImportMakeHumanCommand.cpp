// mensura-cli import-makehuman: a registered training set from a MakeHuman 1.x data folder
// (base.obj + targets), with adults sampled per sex, and optionally a report comparing the
// population's measurements with ANSUR II.
#include "CommandLine.h"
#include "CommonOptions.h"
#include "ProgressLine.h"
#include "Subcommands.h"

#include "core/common/Limits.h"
#include "core/io/AtomicFile.h"
#include "core/io/Json.h"
#include "core/io/TrainingSetFile.h"
#include "core/population/makehuman/AnsurComparison.h"
#include "core/population/makehuman/MakeHumanImporter.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <limits>

namespace mensura::cli {
namespace {

using namespace mensura::makehuman;

JsonValue reportJson(const std::vector<AnsurComparisonRow>& rows, const JsonValue& run) {
  JsonValue doc = JsonValue::object();
  doc.set("run", run);
  JsonValue& list = doc.set("comparison", JsonValue::array());
  for (const AnsurComparisonRow& r : rows) {
    JsonValue row = JsonValue::object();
    row.set("measurement", r.measurement);
    row.set("ansurColumn", r.ansurColumn);
    row.set("sex", toString(r.sex));
    row.set("n", r.population.count);
    row.set("mean", r.population.mean);
    row.set("sd", r.population.sd);
    row.set("ansurN", r.ansur.count);
    row.set("ansurMean", r.ansur.mean);
    row.set("ansurSd", r.ansur.sd);
    row.set("meanDiffPercent", 100.0 * (r.population.mean / r.ansur.mean - 1.0));
    row.set("sdDiffPercent", 100.0 * (r.population.sd / r.ansur.sd - 1.0));
    list.push(std::move(row));
  }
  return doc;
}

} // namespace

int runImportMakeHuman(int argc, char** argv) {
  CommandLine cl("mensura-cli import-makehuman",
                 "write a registered training set of adults built from MakeHuman's CC0 hm08 body\n"
                 "and targets (MakeHuman's macro weighting), with Mensura's measurement set");
  cl.option("data", "DIR", "MakeHuman 1.x data folder: base.obj and targets/ (.target or .gz)")
      .option("out", "DIR", "training-set folder to write")
      .option("subjects", "N", "number of subjects", "100")
      .option("seed", "S", "random seed (the same seed gives the same set)", "1")
      .option("sex", "mixed|male|female", "sex of the subjects; mixed alternates", "mixed")
      .option("format", "ply|obj", "subject and template mesh format", "ply")
      .flag("no-detail", "macro targets only (no measure/ and regional modifiers)")
      .option("report", "FILE",
              "also write the comparison with ANSUR II per sex (.json, else Markdown)")
      .option("ansur", "DIR", "ANSUR II folder for --report (default: DATA/../ansur2)")
      .flag("quiet", "print nothing but errors");
  if (!cl.parse(argc, argv)) return 0;

  MakeHumanImportOptions options;
  options.dataDir = cl.required("data");
  const std::filesystem::path out = cl.required("out");
  // A set of more subjects could not be loaded again (Limits::maxSubjects).
  options.subjects = cl.integer("subjects", 1, static_cast<int>(defaultLimits.maxSubjects));
  options.seed = seedOption(cl);
  if (const synth::SexMix sex = sexOption(cl); sex != synth::SexMix::Mixed)
    options.sex = sex == synth::SexMix::Male ? Sex::Male : Sex::Female;
  options.detailModifiers = !cl.given("no-detail");
  TrainingSetWriteOptions writeOptions;
  const std::string format = cl.text("format");
  if (format == "obj")
    writeOptions.subjectFormat = MeshFormat::Obj;
  else if (format != "ply")
    throw UsageError("--format must be ply or obj, not '" + format + "'");
  checkTrainingSetTarget(out); // before the work: a folder it cannot write is found at once

  const bool quiet = cl.given("quiet");
  ProgressLine progress(quiet);
  progress.update("reading the base mesh and targets", 0, 0);
  options.progress = [&](int done, int total) { progress.update("bodies", done, total); };
  writeOptions.progress = [&](int done, int total) { progress.update("writing", done, total); };
  const auto start = std::chrono::steady_clock::now();
  MakeHumanImportReport report;
  const TrainingSet set = importMakeHuman(options, &report);
  const auto built = std::chrono::steady_clock::now();
  writeTrainingSet(out, set, writeOptions);
  progress.clear();
  const double building = std::chrono::duration<double>(built - start).count();
  const double writing =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - built).count();
  if (!quiet)
    std::printf("%s: %d subjects of %d vertices, %zu measurements, %zu landmarks, %zu parts\n"
                "time: %.2f s (%.2f s base mesh and %d targets, %.2f s morphing and measuring, "
                "%.2f s writing)\n",
                out.string().c_str(), options.subjects, set.templateMesh.vertexCount(),
                set.measurementSet.measurements.size(), set.measurementSet.landmarks.size(),
                set.measurementSet.parts.size(), building + writing, report.secondsLoading,
                report.targetsParsed, report.secondsBuilding, writing);

  if (cl.given("report")) {
    const std::filesystem::path reportFile = cl.text("report");
    std::filesystem::path data = options.dataDir.lexically_normal();
    if (!data.has_filename()) data = data.parent_path(); // "DATA/" names the folder too
    const std::filesystem::path ansurDir =
        cl.given("ansur") ? std::filesystem::path(cl.text("ansur")) : data.parent_path() / "ansur2";
    const std::vector<AnsurComparisonRow> rows =
        compareWithAnsur(set.measurementSet, report.measurements, report.sexes, ansurDir);
    JsonValue run = JsonValue::object();
    run.set("command", "import-makehuman");
    run.set("data", options.dataDir.string());
    run.set("out", out.string());
    run.set("subjects", options.subjects);
    run.set("seed", static_cast<double>(options.seed));
    run.set("detailModifiers", options.detailModifiers);
    run.set("seconds", building + writing);
    run.set("targetsParsed", report.targetsParsed);
    if (reportFile.extension() == ".json") {
      writeJsonFile(reportFile, reportJson(rows, run));
    } else {
      char header[512];
      std::snprintf(header, sizeof header,
                    "# MakeHuman population vs ANSUR II\n\n%d subjects, seed %llu, %s; %.2f s "
                    "(%d targets parsed). Set: %s\n\n",
                    options.subjects, static_cast<unsigned long long>(options.seed),
                    options.detailModifiers ? "macros and detail modifiers" : "macros only",
                    building + writing, report.targetsParsed, out.string().c_str());
      writeFileAtomically(reportFile, std::string(header) + comparisonMarkdown(rows));
    }
    if (!quiet) std::printf("report: %s\n", reportFile.string().c_str());
  }
  return 0;
}

} // namespace mensura::cli
