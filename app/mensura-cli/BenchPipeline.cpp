// mensura-cli bench --suite pipeline: the pipeline's speed goals (one core: feature analysis
// <= 5 ms, stage 1 <= 100 ms, the whole prediction <= 1 s at 60k triangles), as medians per
// stage against the mesh size and the number of measurements given.
//
// By default on synthetic populations: the closed body-sized test mesh at each size, deformed
// per subject by 40 smooth random modes plus a little noise (so the PCA keeps n - 1
// components, as with real scans), measured with the body-like set of 30 measurements; the
// targets are those of held-out subjects, the first K measurements given and the rest
// inferred. With --model, a trained model instead, with targets from its training rows.
#include "Benchmark.h"
#include "CommandLine.h"
#include "PredictionOptions.h"

#include "core/common/SampleQuantile.h"
#include "core/common/ThreadCpuTime.h"
#include "core/fit/PredictionParameterTable.h"
#include "core/fit/Predictor.h"
#include "core/io/ModelFile.h"
#include "core/io/TrainingSetFile.h"
#include "core/measure/Measurer.h"
#include "core/measure/SyntheticMeasurementSet.h"
#include "core/mesh/AnalyticShapes.h"
#include "core/model/Training.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <map>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>

namespace mensura::cli {
namespace {

std::vector<int> integers(const std::string& text, const char* option) {
  std::vector<int> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      const int v = std::stoi(item, &used);
      if (used != item.size() || v <= 0) throw std::invalid_argument(item);
      out.push_back(v);
    } catch (const std::exception&) {
      throw UsageError(std::string("--") + option + " needs positive integers, comma separated");
    }
  }
  if (out.empty()) throw UsageError(std::string("--") + option + " is empty");
  return out;
}

// Subject i of the synthetic population: 40 smooth modes in height and angle about the axis,
// with amplitudes falling off like real shape variation, plus 0.05 mm of per-vertex noise.
Vertices syntheticSubject(const Vertices& base, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  const double height = base.col(1).maxCoeff();
  std::vector<double> a(40);
  for (std::size_t j = 0; j < a.size(); ++j)
    a[j] = normal(rng) * 0.06 / (1.0 + 0.3 * double(j));
  const double stretch = 1.0 + 0.04 * normal(rng);
  Vertices v = base;
  for (Eigen::Index r = 0; r < v.rows(); ++r) {
    const double t = base(r, 1) / height, angle = std::atan2(base(r, 2), base(r, 0));
    double radial = 1.0;
    for (std::size_t j = 0; j < a.size(); ++j) {
      const double k = double(1 + j / 5), m = double(j % 5);
      radial += a[j] * std::sin(M_PI * k * t + 0.7 * double(j)) * std::cos(m * angle + double(j));
    }
    v(r, 0) = base(r, 0) * radial + 0.05 * normal(rng);
    v(r, 2) = base(r, 2) * radial + 0.05 * normal(rng);
    v(r, 1) = base(r, 1) * stretch + 0.05 * normal(rng);
  }
  return v;
}

struct Case {
  std::shared_ptr<const Model> model;
  std::vector<Eigen::VectorXd> targets; // full measurement vectors of subjects not trained on
  double trainSeconds = 0.0;
};

Case syntheticCase(int triangles, int subjects, int heldOut) {
  Case c;
  TrainingSet set;
  set.name = "synthetic ";
  set.name += std::to_string(triangles);
  set.templateMesh = bodySizedTestMesh(std::max(1000, triangles / 2));
  set.measurementSet = syntheticMeasurementSet(set.templateMesh);
  for (int i = 0; i < subjects; ++i) {
    std::string id = "s"; // (not "s" + ...: GCC 12 warns falsely, bug 105329)
    id += std::to_string(i);
    set.subjects.push_back({id, syntheticSubject(set.templateMesh.vertices, unsigned(i)), {}});
  }
  const auto start = std::chrono::steady_clock::now();
  c.model = std::make_shared<const Model>(trainModel(set));
  c.trainSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const Measurer measurer(c.model->faces, c.model->measurementSet);
  for (int i = 0; i < heldOut; ++i)
    c.targets.push_back(measurer.measureAll(
        syntheticSubject(set.templateMesh.vertices, unsigned(1000000 + i))));
  return c;
}

struct Medians {
  double fa = 0, stage1 = 0, stage2 = 0, total = 0, cpu = 0;
  int it1 = 0, it2 = 0;
};

Medians timePredictions(const Predictor& predictor, const Case& c, int given, int repeats,
                        const PredictionParameters& p) {
  std::vector<double> fa, s1, s2, total, cpu, it1, it2;
  for (int r = -1; r < repeats; ++r) { // r = -1: warm-up
    const Eigen::VectorXd& full = c.targets[std::size_t(std::max(r, 0)) % c.targets.size()];
    Targets t(std::size_t(full.size()));
    for (int i = 0; i < std::min<int>(given, int(full.size())); ++i)
      t[std::size_t(i)] = full(i);
    const auto start = std::chrono::steady_clock::now();
    const double cpuStart = threadCpuMilliseconds();
    const PredictionResult res = predictor.predict(t, p);
    const double cpuMs = threadCpuMilliseconds() - cpuStart;
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (r < 0) continue;
    fa.push_back(res.featureAnalysis.cpuMilliseconds);
    s1.push_back(res.stage1.cpuMilliseconds);
    s2.push_back(res.stage2.cpuMilliseconds);
    total.push_back(ms);
    cpu.push_back(cpuMs);
    it1.push_back(res.stage1.iterations);
    it2.push_back(res.stage2.iterations);
  }
  return {sampleMedian(fa),  sampleMedian(s1),       sampleMedian(s2),      sampleMedian(total),
          sampleMedian(cpu), int(sampleMedian(it1)), int(sampleMedian(it2))};
}

// Accuracy: train on all but the first `heldOut` subjects of a set, measure those
// digitally, give all their measurements as targets and report per method and measurement
// kind the mean and max absolute error of the final shape; and how often full is worse than fa.
int runAccuracy(const std::string& setDir, int heldOut, PredictionParameters p) {
  TrainingSet set = loadTrainingSet(setDir);
  if (heldOut < 1 || std::size_t(heldOut) + 2 > set.subjects.size())
    throw UsageError("--held-out must be at least 1 and leave 2 subjects to train on");
  std::vector<Vertices> test;
  std::vector<std::string> heldOutIds;
  for (int i = 0; i < heldOut; ++i) {
    test.push_back(std::move(set.subjects[std::size_t(i)].vertices));
    heldOutIds.push_back(set.subjects[std::size_t(i)].id);
  }
  set.subjects.erase(set.subjects.begin(), set.subjects.begin() + heldOut);
  std::fprintf(stderr, "training on %zu subjects of %s...\n", set.subjects.size(),
               set.name.c_str());
  const auto model = std::make_shared<const Model>(trainModel(set));
  const Measurer measurer(model->faces, model->measurementSet);
  const Predictor predictor(model, true);
  struct Stat {
    double sum = 0, max = 0;
    int n = 0;
  };
  std::map<std::pair<int, std::string>, Stat> stats; // (method, kind)
  int fullWorse = 0, pairs = 0;
  std::map<std::string, Stat> full; // per measurement, method full
  struct Pair {
    double error = 0, fa = 0;
    int subject = 0;
    std::size_t measurement = 0;
  };
  std::vector<std::vector<Pair>> byMethod(3); // every (subject, measurement) pair per method
  std::vector<Pair> worse;                    // pairs where full is worse than fa
  for (std::size_t subject = 0; subject < test.size(); ++subject) {
    const Vertices& v = test[subject];
    const Eigen::VectorXd values = measurer.measureAll(v);
    Targets t(std::size_t(values.size()));
    for (Eigen::Index i = 0; i < values.size(); ++i)
      t[std::size_t(i)] = values(i);
    std::vector<double> fa(std::size_t(values.size()));
    for (const Method m : {Method::FeatureAnalysis, Method::Pca, Method::Full}) {
      p.method = m;
      const PredictionResult r = predictor.predict(t, p);
      for (std::size_t i = 0; i < r.measurements.size(); ++i) {
        const double e = std::abs(r.measurements[i].error());
        Stat& s = stats[{int(m), toString(model->measurementSet.measurements[i].kind())}];
        s.sum += e;
        s.max = std::max(s.max, e);
        ++s.n;
        if (m == Method::FeatureAnalysis) fa[i] = e;
        byMethod[std::size_t(m)].push_back({e, fa[i], int(subject), i});
        if (m == Method::Full) {
          Stat& f = full[model->measurementSet.measurements[i].name];
          f.sum += e;
          f.max = std::max(f.max, e);
          ++f.n;
          ++pairs;
          if (e > fa[i] + 1e-9) {
            ++fullWorse;
            worse.push_back({e, fa[i], int(subject), i});
          }
        }
      }
    }
  }
  std::printf("%d held-out subjects of %s (trained on %zu), all %d measurements given; l %g, "
              "lambda %g, s %d\nabsolute error of the final shape, mm\n\n",
              heldOut, set.name.c_str(), set.subjects.size(), model->measurementCount(), p.l,
              p.lambda, p.s);
  std::printf("%-6s %-14s %6s %10s %10s\n", "method", "kind", "n", "mean", "max");
  for (const auto& [key, s] : stats)
    std::printf("%-6s %-14s %6d %10.4f %10.4f\n", toString(Method(key.first)), key.second.c_str(),
                s.n, s.sum / s.n, s.max);
  std::printf("\nfull worse than fa for %d of %d (subject, measurement) pairs\n", fullWorse,
              pairs);
  const auto& definitions = model->measurementSet.measurements;
  for (const Pair& w : worse)
    std::printf("  subject %s %-32s full %9.4f  fa %9.4f\n",
                heldOutIds[std::size_t(w.subject)].c_str(), definitions[w.measurement].name.c_str(),
                w.error, w.fa);
  for (const Method m : {Method::FeatureAnalysis, Method::Pca, Method::Full}) {
    std::vector<Pair>& all = byMethod[std::size_t(m)];
    std::sort(all.begin(), all.end(),
              [](const Pair& a, const Pair& b) { return a.error > b.error; });
    std::printf("\n%s, largest (subject, measurement) errors (mm):\n", toString(m));
    for (std::size_t i = 0; i < std::min<std::size_t>(4, all.size()); ++i)
      std::printf("  subject %s %-32s %9.4f\n", heldOutIds[std::size_t(all[i].subject)].c_str(),
                  definitions[all[i].measurement].name.c_str(), all[i].error);
  }
  std::vector<std::pair<double, std::string>> worst;
  for (const auto& [name, f] : full)
    worst.emplace_back(f.max, name);
  std::sort(worst.rbegin(), worst.rend());
  std::printf("\nfull, largest errors by measurement (mm):\n");
  for (std::size_t i = 0; i < std::min<std::size_t>(8, worst.size()); ++i)
    std::printf("  %-32s mean %9.4f  max %9.4f\n", worst[i].second.c_str(),
                full[worst[i].second].sum / full[worst[i].second].n, worst[i].first);
  return 0;
}

} // namespace

int runBenchPipeline(int argc, char** argv) {
  CommandLine cl("mensura-cli bench --suite pipeline",
                 "time feature analysis, stage 1 and stage 2 (medians) against the mesh size and\n"
                 "the number of measurements given, on synthetic populations or a trained model");
  cl.option("triangles", "T1,T2,..", "synthetic mesh sizes", "10000,30000,60000")
      .option("subjects", "N", "synthetic training subjects (the PCA keeps N - 1 components)",
              "200")
      .option("measurements", "K1,K2,..", "measurements given (of 30; the rest inferred)",
              "5,15,30")
      .option("repeats", "R", "timed predictions per case (after one warm-up)", "5")
      .option("model", "MODEL", "time this trained model instead (targets: its training rows)")
      .option("set", "DIR", "accuracy instead of speed: train on this set without its first\n"
                            "--held-out subjects and report the errors on those, per method")
      .option("held-out", "N", "with --set: subjects held out", "20");
  addPredictionOptions(cl);
  if (!cl.parse(argc, argv)) return 0;
  const std::vector<int> givens = integers(cl.text("measurements"), "measurements");
  const int repeats = cl.integer("repeats");
  if (repeats < 1) throw UsageError("--repeats must be at least 1");
  const PredictionParameters p = predictionParametersFrom(cl);
  if (cl.given("set")) return runAccuracy(cl.text("set"), cl.integer("held-out"), p);

  std::vector<Case> cases;
  if (cl.given("model")) {
    Case c;
    c.model = std::make_shared<const Model>(readModel(cl.text("model")));
    for (Eigen::Index i = 0; i < std::min<Eigen::Index>(c.model->trainingMeasurements.rows(), 10);
         ++i)
      c.targets.push_back(c.model->trainingMeasurements.row(i).transpose());
    cases.push_back(std::move(c));
  } else {
    for (const int t : integers(cl.text("triangles"), "triangles")) {
      std::fprintf(stderr, "training a synthetic model at %d triangles...\n", t);
      cases.push_back(syntheticCase(t, cl.integer("subjects"), 5));
    }
  }

  std::printf("stage-2 solver %s, method %s, %d timed predictions per row (medians, ms; fa,\n"
              "stage 1, stage 2 and cpu are the predicting thread's CPU time, the figure that\n"
              "holds on a busy machine; total is the wall clock)\n\n",
              toString(p.stage2Solver), toString(p.method), repeats);
  std::printf("%9s %8s %4s %5s | %8s %9s %5s %9s %5s %9s %9s | %10s %7s\n", "triangles",
              "vertices", "k", "given", "fa", "stage 1", "it", "stage 2", "it", "total", "cpu",
              "cpu us/v", "train s");
  for (const Case& c : cases) {
    const Predictor predictor(c.model, p.method == Method::Full);
    for (const int given : givens) {
      const Medians m = timePredictions(predictor, c, given, repeats, p);
      std::printf("%9d %8d %4d %5d | %8.2f %9.1f %5d %9.1f %5d %9.1f %9.1f | %10.2f %7.1f\n",
                  int(c.model->faces.rows()), c.model->vertexCount(), c.model->componentCount(),
                  std::min(given, c.model->measurementCount()), m.fa, m.stage1, m.it1, m.stage2,
                  m.it2, m.total, m.cpu, 1000.0 * m.cpu / c.model->vertexCount(),
                  c.trainSeconds);
    }
  }
  std::printf("\nLinear growth shows as a constant cpu us/vertex for equal 'given'.\n");
  return 0;
}

} // namespace mensura::cli
