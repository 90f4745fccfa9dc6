// mensura-cli bench --suite mass: body weight on real people. For a seeded sample of
// ANSUR II rows of each sex, through the built-in model of that sex:
//  - calibration: the body predicted from every mapped measurement but the weight; the density
//    that makes those bodies weigh what the people did, in the least-squares sense
//    (rho* = rho sum(m w) / sum(m^2), m the predicted masses at the model's density rho), which
//    is how builtInBodyDensity was chosen;
//  - the goal: stature, chest, waist, hip and weight given; |mass - weight| / weight per body,
//    and the share within 1 %.
#include "CommandLine.h"
#include "ProgressLine.h"

#include "core/common/ParallelFor.h"
#include "core/common/SampleQuantile.h"
#include "core/eval/AnsurSample.h"
#include "core/fit/Predictor.h"
#include "core/io/AtomicFile.h"
#include "core/io/ModelFile.h"
#include "core/population/BuiltInPopulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

namespace mensura::cli {

namespace {

const std::vector<std::string> fourMeasurements{"stature", "chest_circumference",
                                                "waist_circumference", "buttock_circumference"};

struct MassOutcome {
  double weight = 0.0;      // kg, the row's
  double calibration = 0.0; // kg, the body from every other measurement
  double fourInferred = 0.0; // kg, the body from the four alone (weight inferred)
  double fitted = 0.0;      // kg, the body from the four and the weight
  bool plausible = true;    // of the fitted body
  std::string source;       // the row, and why a stage was not kept, for the misses' list
};

double quantile(std::vector<double> v, double p) { return sampleQuantile(std::move(v), p, 0.0); }

std::string sexReport(const char* sex, double density, const std::vector<MassOutcome>& outcomes,
                      double wallSeconds) {
  double mw = 0.0, mm = 0.0;
  std::vector<double> calibrated, fitted, inferred;
  int within = 0, implausible = 0;
  for (const MassOutcome& o : outcomes) {
    mw += o.calibration * o.weight;
    mm += o.calibration * o.calibration;
  }
  const double scale = mm > 0.0 ? mw / mm : 1.0;
  for (const MassOutcome& o : outcomes) {
    calibrated.push_back(100.0 * (scale * o.calibration - o.weight) / o.weight);
    inferred.push_back(100.0 * (scale * o.fourInferred - o.weight) / o.weight);
    const double e = 100.0 * std::abs(o.fitted - o.weight) / o.weight;
    fitted.push_back(e);
    within += e <= 1.0;
    implausible += !o.plausible;
  }
  const auto absolute = [](std::vector<double> v) {
    for (double& x : v) x = std::abs(x);
    return v;
  };
  std::ostringstream out;
  char line[600];
  std::snprintf(line, sizeof line,
                "## %s: %zu ANSUR II rows (%.0f s wall)\n\n"
                "Calibration (every mapped measurement but the weight): the model's density %.1f "
                "kg/m^3 would best be %.1f kg/m^3 (x %.4f). With it, predicted minus real weight: "
                "median %+.2f %%, |error| median %.2f %%, p95 %.2f %%.\n\n"
                "Weight inferred from stature, chest, waist and hip alone (at the calibrated "
                "density): |error| median %.2f %%, p95 %.2f %%.\n\n"
                "**Goal** (stature, chest, waist, hip and weight given): |mass - weight| / weight "
                "median %.4f %%, p95 %.4f %%, max %.4f %%; within 1 %%: %d of %zu. Bodies failing "
                "a plausibility check: %d.\n\n",
                sex, outcomes.size(), wallSeconds, density, density * scale, scale,
                quantile(calibrated, 0.5), quantile(absolute(calibrated), 0.5),
                quantile(absolute(calibrated), 0.95), quantile(absolute(inferred), 0.5),
                quantile(absolute(inferred), 0.95), quantile(fitted, 0.5), quantile(fitted, 0.95),
                fitted.empty() ? 0.0 : *std::max_element(fitted.begin(), fitted.end()), within,
                outcomes.size(), implausible);
  out << line;
  std::vector<const MassOutcome*> misses;
  for (const MassOutcome& o : outcomes)
    if (std::abs(o.fitted - o.weight) > 0.01 * o.weight) misses.push_back(&o);
  std::sort(misses.begin(), misses.end(), [](const MassOutcome* a, const MassOutcome* b) {
    return std::abs(a->fitted - a->weight) / a->weight > std::abs(b->fitted - b->weight) / b->weight;
  });
  for (std::size_t k = 0; k < misses.size() && k < 20; ++k) {
    std::snprintf(line, sizeof line, "- %.2f %% off: ",
                  100.0 * (misses[k]->fitted - misses[k]->weight) / misses[k]->weight);
    out << line << misses[k]->source << "\n";
  }
  if (!misses.empty()) out << "\n";
  return out.str();
}

} // namespace

int runBenchMass(int argc, char** argv) {
  CommandLine cl("mensura-cli bench --suite mass",
                 "body weight on real people: the density calibration of the built-in models "
                 "and the 1 % goal (stature, chest, waist, hip and weight given) on ANSUR II rows");
  cl.option("ansur", "DIR", "the ANSUR II folder", "../shared/data/ansur2")
      .option("rows", "N", "rows per sex, picked by a seeded shuffle", "500")
      .option("seed", "N", "of the shuffle", "1")
      .option("threads", "N", "parallel predictions; 0 = one per core", "0")
      .option("model-female", "MODEL", "instead of the built-in women (another resolution, say)", "")
      .option("model-male", "MODEL", "instead of the built-in men", "")
      .option("out", "FILE.md", "also write the report there", "");
  if (!cl.parse(argc, argv)) return 0;
  const int rows = cl.integer("rows", 1, 10000);
  const int threads = cl.integer("threads", 0, 256);
  const auto seed = std::uint64_t(cl.integer("seed", 0, 1 << 30));

  ProgressLine progress(false);
  std::string text = "# Body weight on real people\n\n";
  double pooledMw = 0.0, pooledMm = 0.0, pooledDensity = 0.0; // both sexes' least squares
  for (const synth::SexMix sex : {synth::SexMix::Female, synth::SexMix::Male}) {
    const std::string file =
        cl.text(sex == synth::SexMix::Female ? "model-female" : "model-male");
    const std::shared_ptr<const Model> model =
        !file.empty() ? std::make_shared<const Model>(readModel(file))
                      : builtInModel(sex, defaultModelCacheDirectory(),
                                     [&](const std::string& step, int done, int total) {
                                       progress.update(std::string(toString(sex)) + " model: " + step,
                                                       done, total);
                                     });
    progress.clear();
    const MeasurementSet& set = model->measurementSet;
    int massIndex = -1;
    for (int i = 0; i < model->measurementCount(); ++i)
      if (set.measurements[std::size_t(i)].isMass()) massIndex = i;
    if (massIndex < 0)
      throw std::runtime_error((file.empty() ? std::string("the built-in model") : file) +
                               " has no body mass measurement");
    const double density = std::get<MassDefinition>(set.measurements[std::size_t(massIndex)].shape).density;
    const Predictor predictor(model, true);
    const std::vector<eval::AnsurSample> samples = eval::sampleAnsurRows(
        cl.text("ansur"), set, sex == synth::SexMix::Female ? 1.0 : 0.0, rows, seed);

    std::vector<MassOutcome> outcomes(samples.size());
    std::mutex m;
    int done = 0;
    const PredictionParameters parameters;
    const auto start = std::chrono::steady_clock::now();
    parallelFor(int(samples.size()), threads, [&](int k) {
      const Targets& row = samples[std::size_t(k)].targets;
      MassOutcome o;
      o.weight = row[std::size_t(massIndex)].value_or(0.0);
      Targets others = row;
      others[std::size_t(massIndex)].reset();
      o.calibration = predictor.predict(others, parameters).measurements[std::size_t(massIndex)].achieved;
      Targets four(row.size());
      for (std::size_t i = 0; i < row.size(); ++i)
        if (std::find(fourMeasurements.begin(), fourMeasurements.end(), set.measurements[i].name) !=
            fourMeasurements.end())
          four[i] = row[i];
      o.fourInferred = predictor.predict(four, parameters).measurements[std::size_t(massIndex)].achieved;
      four[std::size_t(massIndex)] = row[std::size_t(massIndex)];
      const PredictionResult fitted = predictor.predict(four, parameters);
      o.fitted = fitted.measurements[std::size_t(massIndex)].achieved;
      o.plausible = fitted.plausibility.plausible();
      o.source = samples[std::size_t(k)].source;
      for (const auto& [stage, report] : {std::pair{"stage 1", &fitted.stage1},
                                          std::pair{"stage 2", &fitted.stage2}}) {
        if (!report->rejectedBecause.empty())
          o.source += std::string("; ") + stage + " not kept: " + report->rejectedBecause;
        if (!report->retriedBecause.empty())
          o.source += std::string("; ") + stage + ": " + report->retriedBecause;
      }
      outcomes[std::size_t(k)] = o;
      const std::lock_guard lock(m);
      progress.update(std::string(toString(sex)) + " rows", ++done, int(samples.size()));
    });
    progress.clear();
    std::erase_if(outcomes, [](const MassOutcome& o) { return !(o.weight > 0.0); });
    for (const MassOutcome& o : outcomes) {
      pooledMw += o.calibration * o.weight;
      pooledMm += o.calibration * o.calibration;
    }
    pooledDensity = density;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string part = sexReport(toString(sex), density, outcomes, wall);
    std::fputs(part.c_str(), stdout);
    std::fflush(stdout);
    text += part;
  }
  char line[200];
  std::snprintf(line, sizeof line, "Both sexes: the least-squares density is %.1f kg/m^3.\n",
                pooledMm > 0.0 ? pooledDensity * pooledMw / pooledMm : 0.0);
  std::fputs(line, stdout);
  text += line;
  if (!cl.text("out").empty()) writeFileAtomically(cl.text("out"), text);
  return 0;
}

} // namespace mensura::cli
