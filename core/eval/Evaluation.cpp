#include "core/eval/Evaluation.h"

#include "core/common/InputError.h"
#include "core/eval/AnsurSample.h"
#include "core/eval/MeasurementGaussian.h"
#include "core/eval/SubjectSplit.h"
#include "core/model/MeasurementInference.h"
#include "core/model/Training.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

namespace mensura::eval {

TrainingSet subsetOf(const TrainingSet& set, const std::vector<int>& subjects) {
  TrainingSet out;
  out.name = set.name;
  out.templateMesh = set.templateMesh;
  out.measurementSet = set.measurementSet;
  for (const int i : subjects)
    out.subjects.push_back(set.subjects.at(std::size_t(i)));
  return out;
}

std::shared_ptr<const SgplvmBodyPredictor> trainSgplvm(std::shared_ptr<const Model> model,
                                                       const TrainingSet& set,
                                                       const SharedGplvmOptions& options,
                                                       double varianceShare) {
  std::vector<const Vertices*> shapes;
  for (const TrainingSubject& s : set.subjects)
    shapes.push_back(&s.vertices);
  const Eigen::MatrixXd weights = trainingWeights(*model, shapes);
  return std::make_shared<const SgplvmBodyPredictor>(std::move(model), weights, options,
                                                     varianceShare);
}

std::uint64_t derivedSeed(std::uint64_t seed, const std::string& purpose) {
  std::uint64_t h = 1469598103934665603ULL; // FNV-1a of the purpose, mixed with the seed
  for (const char c : purpose)
    h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  std::uint64_t z = seed + h + 0x9e3779b97f4a7c15ULL; // one SplitMix64 step
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

namespace {

bool has(const std::vector<Method>& methods, Method m) {
  return std::find(methods.begin(), methods.end(), m) != methods.end();
}

Targets allGiven(const Eigen::VectorXd& values) {
  Targets t;
  for (Eigen::Index i = 0; i < values.size(); ++i)
    t.emplace_back(values(i));
  return t;
}

double femaleShare(const TrainingSet& set) {
  int women = 0, known = 0;
  for (const TrainingSubject& s : set.subjects)
    if (const auto it = s.metadata.find("sex"); it != s.metadata.end()) {
      ++known;
      women += it->second == "female";
    }
  return known ? double(women) / known : 0.5;
}

} // namespace

EvaluationResult runEvaluation(const TrainingSet& set, const EvaluationOptions& options,
                               const EvaluationProgress& progress) {
  const auto start = std::chrono::steady_clock::now();
  const auto seconds = [](auto from) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - from).count();
  };
  if (options.protocols.empty() || options.methods.empty())
    throw std::invalid_argument("the evaluation needs at least one protocol and one method");
  if (options.samples < 1) throw std::invalid_argument("the sample count must be positive");
  std::mutex reporting;
  const auto report = [&](const std::string& step, int done, int total) {
    if (!progress) return;
    const std::lock_guard lock(reporting);
    progress(step, done, total);
  };

  const SubjectSplit split =
      splitSubjects(int(set.subjects.size()), options.trainingSubjects, options.heldOutSubjects,
                    derivedSeed(options.seed, "split"));
  const TrainingSet training = subsetOf(set, split.training);
  report("training the model", 0, 1);
  TrainingOptions trainingOptions;
  trainingOptions.threads = options.threads;
  const auto model = std::make_shared<const Model>(trainModel(training, trainingOptions));
  std::shared_ptr<const SgplvmBodyPredictor> sgplvm;
  if (has(options.methods, Method::Sgplvm)) {
    report("training the SGPLVM", 0, 1);
    sgplvm = trainSgplvm(model, training, options.sgplvm, options.sgplvmVarianceShare);
  }
  const MethodSuite suite(model, options.methods, sgplvm, options.roughnessFactor);

  EvaluationResult result;
  result.setName = set.name;
  result.trainingSubjects = int(split.training.size());
  result.heldOutSubjects = int(split.holdout.size());
  result.pcaComponents = model->componentCount();
  result.checkedComponents = suite.shapeSpaceCheck().checkedComponents();
  if (sgplvm) {
    result.sgplvmLatentDimensions = sgplvm->gplvm().latentDimensions();
    result.sgplvmComponents = sgplvm->keptComponents();
  }
  result.seed = options.seed;
  result.threads = std::max(1, options.threads > 0 ? options.threads
                                                   : int(std::thread::hardware_concurrency()));
  result.measurements = model->measurementSet.measurements;
  result.methods = options.methods;
  result.trainingSeconds = seconds(start);

  // Each protocol's inputs.
  const MeasurementGaussian gaussian(model->measurementStatistics);
  const auto completedMahalanobis = [&](const Targets& t) {
    return gaussian.mahalanobis(inferMeasurements(model->measurementStatistics, t).values);
  };
  std::vector<std::vector<const Vertices*>> truthOf;
  for (const Protocol& protocol : options.protocols) {
    ProtocolRun run;
    run.protocol = protocol;
    std::vector<const Vertices*> runTruths;
    const std::string name = protocol.name();
    switch (protocol.kind) {
    case Protocol::Kind::Close:
    case Protocol::Kind::Shell: {
      run.parameters = options.synthetic;
      const std::uint64_t seed = derivedSeed(options.seed, name);
      const Eigen::MatrixXd draws = protocol.kind == Protocol::Kind::Close
                                        ? gaussian.sampleClose(options.samples, seed)
                                        : gaussian.sampleShell(protocol.k, options.samples, seed);
      for (Eigen::Index i = 0; i < draws.rows(); ++i) {
        const Eigen::VectorXd x = draws.row(i).transpose();
        run.inputs.push_back({(protocol.kind == Protocol::Kind::Close ? "N(mu, Sigma) draw "
                                                                      : "S_" + name + " draw ") +
                                  std::to_string(i + 1),
                              allGiven(x), gaussian.mahalanobis(x)});
        runTruths.push_back(nullptr);
      }
      break;
    }
    case Protocol::Kind::Real: {
      run.parameters = options.real;
      if (split.holdout.empty())
        throw std::invalid_argument("the real protocol needs held-out subjects (--holdout)");
      for (const int s : split.holdout) {
        const TrainingSubject& subject = set.subjects[std::size_t(s)];
        const Eigen::VectorXd x = suite.measurer().measureAll(subject.vertices);
        run.inputs.push_back({"subject " + subject.id, allGiven(x), gaussian.mahalanobis(x)});
        runTruths.push_back(&subject.vertices);
      }
      break;
    }
    case Protocol::Kind::Meas: {
      run.parameters = options.measured;
      if (options.ansurFolder.empty())
        throw std::invalid_argument("the meas protocol needs the ANSUR II folder");
      for (AnsurSample& a :
           sampleAnsurRows(options.ansurFolder, model->measurementSet, femaleShare(training),
                           options.samples, derivedSeed(options.seed, name))) {
        const double d = completedMahalanobis(a.targets);
        run.inputs.push_back({a.source, std::move(a.targets), d});
        runTruths.push_back(nullptr);
      }
      break;
    }
    }
    run.outcomes.resize(run.inputs.size());
    result.protocols.push_back(std::move(run));
    truthOf.push_back(std::move(runTruths));
  }

  // Every (protocol, input) is one task; each writes only its own slot.
  std::vector<std::pair<std::size_t, std::size_t>> tasks;
  for (std::size_t p = 0; p < result.protocols.size(); ++p)
    for (std::size_t i = 0; i < result.protocols[p].inputs.size(); ++i)
      tasks.emplace_back(p, i);
  std::atomic<int> done{0};
  const int total = int(tasks.size());
  report("predicting", 0, total);
  parallelFor(total, options.threads, [&](int t) {
    const auto [p, i] = tasks[std::size_t(t)];
    ProtocolRun& run = result.protocols[p];
    const Vertices* truth = truthOf[p][i];
    std::optional<SurfaceDistance> surface;
    if (truth) surface.emplace(*truth, model->faces);
    run.outcomes[i] = suite.run(run.inputs[i].targets, run.parameters, truth,
                                surface ? &*surface : nullptr);
    report("predicting", ++done, total);
  });
  result.totalSeconds = seconds(start);
  return result;
}

} // namespace mensura::eval
