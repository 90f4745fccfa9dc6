// mensura-cli bench --suite real: real people through the built-in models. Every row
// of ANSUR-style CSVs goes through the model of its sex, in parallel, with every mapped
// measurement given and/or only the four a designer sets first; --sweep takes each slider
// alone to its minimum and maximum (the population's +-4 SD) and to +-3 SD. It reports, per
// measurement, |error| as median / p95 / p99 / max, the bodies failing each plausibility
// check, the seconds per body, and the worst rows by name, so that one can be rendered
// without a rerun (`predict --csv FILE --row N`).
#include "CommandLine.h"
#include "ProgressLine.h"

#include "core/common/ParallelFor.h"
#include "core/common/SampleQuantile.h"
#include "core/fit/Predictor.h"
#include "core/io/AtomicFile.h"
#include "core/io/CsvTable.h"
#include "core/io/MeasurementTargetsFile.h"
#include "core/population/BuiltInPopulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

namespace mensura::cli {

namespace {

// What a designer sets first.
const std::vector<std::string> fourMeasurements{"stature", "chest_circumference",
                                                "waist_circumference", "buttock_circumference"};

struct Case {
  std::string name;  // "FILE row N (subjectid)" or "sweep: male waist_circumference -3 SD"
  const Model* model = nullptr;
  const Predictor* predictor = nullptr;
  Targets targets;
};

struct Outcome {
  std::vector<std::pair<int, double>> errors; // given measurement, |error| mm (against given)
  std::vector<std::string> failedChecks;
  bool adjusted = false;        // targets contradicted each other (LandmarkTriangles)
  double mahalanobisPercentile = 0.0;
  double cpuSeconds = 0.0;
  double worstError = 0.0;      // relative to the measurement's limit
  std::string worstMeasurement;
  bool broken = false;
};

double quantile(std::vector<double> v, double p) { return sampleQuantile(std::move(v), p, 0.0); }

Outcome run(const Case& c, const PredictionParameters& parameters) {
  const PredictionResult r = c.predictor->predict(c.targets, parameters);
  Outcome o;
  const auto& ms = c.model->measurementSet.measurements;
  for (std::size_t i = 0; i < ms.size(); ++i) {
    if (!c.targets[i]) continue;
    const double e = std::abs(r.measurements[i].achieved - *c.targets[i]);
    o.errors.emplace_back(int(i), e);
    const double relative = e / missLimit(ms[i], *c.targets[i]);
    if (relative > o.worstError) {
      char text[160];
      std::snprintf(text, sizeof text, "%s %.2f %s", ms[i].name.c_str(), e,
                    ms[i].isMass() ? "kg" : "mm");
      o.worstError = relative;
      o.worstMeasurement = text;
    }
  }
  o.broken = o.worstError > 1.0;
  for (const PlausibilityCheck& check : r.plausibility.checks)
    if (!check.passed) o.failedChecks.push_back(check.name);
  o.adjusted = !r.adjustedTargets.empty();
  o.mahalanobisPercentile = r.plausibility.mahalanobisPercentile;
  o.cpuSeconds = (r.featureAnalysis.cpuMilliseconds + r.stage1.cpuMilliseconds +
                  r.stage2.cpuMilliseconds) / 1000.0;
  return o;
}

// The report of one set of cases (a mode, or the sweep) as Markdown.
std::string report(const std::string& title, const std::vector<Case>& cases,
                   const std::vector<Outcome>& outcomes, double wallSeconds, int worstRows) {
  std::ostringstream out;
  char line[512];
  std::size_t broken = 0, brokenContradicting = 0, adjusted = 0, implausible = 0, beyondP99 = 0;
  std::map<std::string, std::size_t> failures;
  std::vector<double> cpu;
  std::map<std::string, std::vector<double>> errors; // by measurement name, in model order below
  std::vector<std::string> order;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const Outcome& o = outcomes[k];
    broken += o.broken;
    brokenContradicting += o.broken && o.adjusted;
    adjusted += o.adjusted;
    implausible += !o.failedChecks.empty();
    beyondP99 += o.mahalanobisPercentile > 99.0;
    for (const std::string& f : o.failedChecks) ++failures[f];
    cpu.push_back(o.cpuSeconds);
    for (const auto& [i, e] : o.errors) {
      const std::string& name = cases[k].model->measurementSet.measurements[std::size_t(i)].name;
      if (!errors.contains(name)) order.push_back(name);
      errors[name].push_back(e);
    }
  }
  out << "## " << title << "\n\n";
  std::snprintf(line, sizeof line,
                "%zu bodies in %.0f s wall (%.3f s per body; CPU per body median %.3f s, p95 "
                "%.3f s). Broken (a girth > 10 mm or another measurement > 1 mm off): %zu, %zu of "
                "them with targets that contradict. Failing a plausibility check: %zu. Targets that "
                "contradict (fitted by shares): %zu. Leading-components Mahalanobis beyond the "
                "training set's P99: %zu (%.1f %%).\n\n",
                cases.size(), wallSeconds, cases.empty() ? 0.0 : wallSeconds / double(cases.size()),
                quantile(cpu, 0.5), quantile(cpu, 0.95), broken, brokenContradicting, implausible,
                adjusted, beyondP99,
                cases.empty() ? 0.0 : 100.0 * double(beyondP99) / double(cases.size()));
  out << line;
  out << "| measurement | bodies | median | p95 | p99 | max (mm; kg for body_mass) |\n|---|---|---|---|---|---|\n";
  std::vector<double> all;
  for (const std::string& name : order) {
    const std::vector<double>& v = errors[name];
    all.insert(all.end(), v.begin(), v.end());
    std::snprintf(line, sizeof line, "| %s | %zu | %.3f | %.3f | %.3f | %.3f |\n", name.c_str(),
                  v.size(), quantile(v, 0.5), quantile(v, 0.95), quantile(v, 0.99),
                  v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()));
    out << line;
  }
  std::snprintf(line, sizeof line, "| all | %zu | %.3f | %.3f | %.3f | %.3f |\n\n", all.size(),
                quantile(all, 0.5), quantile(all, 0.95), quantile(all, 0.99),
                all.empty() ? 0.0 : *std::max_element(all.begin(), all.end()));
  out << line;
  out << "| plausibility check | bodies failing |\n|---|---|\n";
  if (failures.empty()) out << "| (none) | 0 |\n";
  for (const auto& [name, count] : failures) out << "| " << name << " | " << count << " |\n";
  out << "\nWorst bodies (error against its limit, then failed checks):\n\n";
  std::vector<std::size_t> rank(cases.size());
  for (std::size_t k = 0; k < rank.size(); ++k) rank[k] = k;
  const auto badness = [&](std::size_t k) {
    return outcomes[k].worstError + 100.0 * double(outcomes[k].failedChecks.size());
  };
  std::sort(rank.begin(), rank.end(), [&](std::size_t a, std::size_t b) { return badness(a) > badness(b); });
  for (std::size_t n = 0; n < rank.size() && int(n) < worstRows; ++n) {
    const Outcome& o = outcomes[rank[n]];
    std::string checks;
    for (const std::string& f : o.failedChecks) checks += (checks.empty() ? "; fails: " : ", ") + f;
    out << "- " << cases[rank[n]].name << ": " << (o.worstMeasurement.empty() ? "-" : o.worstMeasurement)
        << (o.adjusted ? " (targets contradict)" : "") << checks << "\n";
  }
  out << "\n";
  return out.str();
}

} // namespace

int runBenchReal(int argc, char** argv) {
  CommandLine cl("mensura-cli bench --suite real",
                 "real people through the built-in model of their sex: every row of ANSUR-style "
                 "CSVs, with every mapped measurement given and with only stature, chest, waist "
                 "and hip; --sweep: each slider alone at its ends and at +-3 SD");
  cl.option("csv", "FILE[,FILE...]", "ANSUR-style CSVs (a Gender column picks the model)",
            "../shared/data/ansur2/ANSUR II FEMALE Public.csv,../shared/data/ansur2/ANSUR II MALE Public.csv")
      .option("mode", "all|four|both", "which targets of each row are given", "both")
      .option("rows", "N", "the first N rows of each CSV (0: every row)", "0")
      .flag("sweep", "also take each slider alone to its ends (+-4 SD) and to +-3 SD, per sex")
      .option("worst", "K", "worst bodies listed per table", "10")
      .option("threads", "N", "parallel predictions; 0 = one per core", "0")
      .option("out", "FILE.md", "also write the tables there", "");
  if (!cl.parse(argc, argv)) return 0;
  const std::string mode = cl.text("mode");
  if (mode != "all" && mode != "four" && mode != "both")
    throw UsageError("--mode must be all, four or both, not '" + mode + "'");
  const int rowLimit = cl.integer("rows", 0, 1000000);
  const int worst = cl.integer("worst", 0, 1000);
  const int threads = cl.integer("threads", 0, 256);

  ProgressLine progress(false);
  std::map<synth::SexMix, std::shared_ptr<const Model>> models;
  std::map<const Model*, std::unique_ptr<Predictor>> predictors;
  const auto modelOf = [&](synth::SexMix sex) -> const Model& {
    std::shared_ptr<const Model>& m = models[sex];
    if (!m) {
      m = builtInModel(sex, defaultModelCacheDirectory(), [&](const std::string& step, int done, int total) {
        progress.update(std::string(toString(sex)) + " model: " + step, done, total);
      });
      progress.clear();
      predictors[m.get()] = std::make_unique<Predictor>(m, true);
    }
    return *m;
  };

  std::vector<Case> all, four, sweep;
  std::stringstream files(cl.text("csv"));
  for (std::string file; std::getline(files, file, ',');) {
    const CsvTable table = CsvTable::read(file);
    const auto id = table.findColumn("subjectid");
    const std::size_t rows = rowLimit > 0 ? std::min(table.rowCount(), std::size_t(rowLimit)) : table.rowCount();
    for (std::size_t row = 0; row < rows; ++row) {
      const auto sex = sexMixFromString(sexOfCsvRow(table, row)).value_or(synth::SexMix::Mixed);
      const Model& model = modelOf(sex);
      if (row == 0) requireMeasurementColumns(table, model.measurementSet);
      Case c;
      c.name = file.substr(file.find_last_of('/') + 1) + " row " + std::to_string(row + 1) +
               (id ? " (" + table.cell(row, *id) + ")" : "");
      c.model = &model;
      c.predictor = predictors[&model].get();
      c.targets = targetsFromCsvRow(table, row, model.measurementSet, &model.measurementStatistics);
      if (mode != "four") all.push_back(c);
      if (mode != "all") {
        for (std::size_t i = 0; i < c.targets.size(); ++i)
          if (std::find(fourMeasurements.begin(), fourMeasurements.end(),
                        model.measurementSet.measurements[i].name) == fourMeasurements.end())
            c.targets[i].reset();
        four.push_back(c);
      }
    }
  }
  if (cl.given("sweep"))
    for (const synth::SexMix sex : {synth::SexMix::Female, synth::SexMix::Male}) {
      const Model& model = modelOf(sex);
      const MeasurementStatistics& s = model.measurementStatistics;
      for (int i = 0; i < model.measurementCount(); ++i)
        for (const double k : {-4.0, -3.0, 3.0, 4.0}) {
          Case c;
          char name[200];
          std::snprintf(name, sizeof name, "sweep: %s %s %+.0f SD%s", toString(sex),
                        model.measurementSet.measurements[std::size_t(i)].name.c_str(), k,
                        std::abs(k) == 4.0 ? " (slider end)" : "");
          c.name = name;
          c.model = &model;
          c.predictor = predictors[&model].get();
          c.targets.assign(std::size_t(model.measurementCount()), std::nullopt);
          c.targets[std::size_t(i)] = s.mean[i] + k * std::sqrt(s.covariance(i, i));
          sweep.push_back(c);
        }
    }

  const PredictionParameters parameters; // the defaults a designer gets
  std::string text = "# Real people through the built-in models\n\n";
  for (const auto& [title, cases] : {std::pair{"All mapped measurements given", &all},
                               std::pair{"Stature, chest, waist and hip given", &four},
                               std::pair{"Sweep: each slider alone", &sweep}}) {
    if (cases->empty()) continue;
    std::vector<Outcome> outcomes(cases->size());
    std::mutex m;
    int done = 0;
    const auto start = std::chrono::steady_clock::now();
    parallelFor(int(cases->size()), threads, [&](int k) {
      outcomes[std::size_t(k)] = run((*cases)[std::size_t(k)], parameters);
      const std::lock_guard lock(m);
      progress.update(title, ++done, int(cases->size()));
    });
    progress.clear();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string table = report(title, *cases, outcomes, wall, worst);
    std::fputs(table.c_str(), stdout);
    std::fflush(stdout);
    text += table;
  }
  if (!cl.text("out").empty()) writeFileAtomically(cl.text("out"), text);
  return 0;
}

} // namespace mensura::cli
