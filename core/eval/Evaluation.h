#pragma once
// The paper's §5 experiments as one call (what `mensura-cli eval` runs): split a registered set
// into training and held-out subjects, train the model (and the SGPLVM), draw each protocol's
// inputs, predict every input with every method in parallel, and score the results. Results
// do not depend on the thread count: each (input, method) has its own slot and every random
// draw comes from the seed.

#include "core/common/ParallelFor.h"
#include "core/eval/EvaluationResult.h"
#include "core/eval/SharedGplvm.h"
#include "core/model/TrainingSet.h"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

namespace mensura::eval {

struct EvaluationOptions {
  std::vector<Protocol> protocols = parseProtocols("close,2,4,real,meas");
  std::vector<Method> methods = parseMethods("fa,sgplvm,pca,full");
  int trainingSubjects = 0; // 0: every subject that is not held out
  int heldOutSubjects = 50; // the `real` inputs (held out whether or not `real` runs)
  int samples = 200;        // inputs of close, k and meas
  std::uint64_t seed = 1;
  int threads = 0;                  // 0: one per core
  std::filesystem::path ansurFolder; // for meas

  // Paper §4.3: l = 3 for synthetic inputs and l = 10 for measurements of real subjects; §5.3
  // uses l = 3 for tape measurements (it also sets lambda = 1 there, i.e. no stage 2; we keep
  // lambda = 0.1 so that `meas` still tests stage 2).
  PredictionParameters synthetic = withL(3.0);
  PredictionParameters real = withL(10.0);
  PredictionParameters measured = withL(3.0);

  SharedGplvmOptions sgplvm;
  double sgplvmVarianceShare = 0.999;
  double roughnessFactor = 1.2;

  static PredictionParameters withL(double l) {
    PredictionParameters p;
    p.l = l;
    return p;
  }
};

// Called from worker threads (serialised by a lock) with a step name and how far it is.
using EvaluationProgress = std::function<void(const std::string& step, int done, int total)>;

// set: in, a registered training set with enough subjects for the split.
// Throws InputError for a set or ANSUR folder that cannot be used, std::invalid_argument for
// bad options.
EvaluationResult runEvaluation(const TrainingSet& set, const EvaluationOptions& options,
                               const EvaluationProgress& progress = {});

// Pieces runEvaluation shares with the small-training-set experiment.
// The set restricted to the given subjects (copies their vertices).
TrainingSet subsetOf(const TrainingSet& set, const std::vector<int>& subjects);
// The SGPLVM of a model trained on `set` (the subjects in model order).
std::shared_ptr<const SgplvmBodyPredictor> trainSgplvm(std::shared_ptr<const Model> model,
                                                       const TrainingSet& set,
                                                       const SharedGplvmOptions& options,
                                                       double varianceShare);
// A seed for one purpose ("close", "meas", ...) derived from the run's seed.
std::uint64_t derivedSeed(std::uint64_t seed, const std::string& purpose);
using mensura::parallelFor; // core/common/ParallelFor.h

} // namespace mensura::eval
