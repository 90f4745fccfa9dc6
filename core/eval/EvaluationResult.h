#pragma once
// What an evaluation run found, per protocol, input and method, and its summaries in the form
// of the paper's tables: Table 2 (mean error over all measurements per protocol and method) and
// Table 3 (per measurement mean, std and max). The JSON and Markdown reports and the plots all
// read these; none recomputes an error.

#include "core/eval/ErrorStatistics.h"
#include "core/eval/MethodSuite.h"
#include "core/eval/Protocol.h"
#include "core/fit/Prediction.h"
#include "core/measure/MeasurementDefinition.h"

#include <optional>
#include <string>
#include <vector>

namespace mensura::eval {

struct ProtocolInput {
  std::string source;      // "N(mu, Sigma) draw 12", "subject mh0042-male", "ANSUR ... row 7"
  Targets targets;         // what the methods were given
  double mahalanobis = 0.0; // of the (completed) input from the training measurements' Gaussian
};

struct ProtocolRun {
  Protocol protocol;
  PredictionParameters parameters; // l, lambda, s used for fa / pca / full
  std::vector<ProtocolInput> inputs;
  // outcomes[i][j]: input i through method j (EvaluationResult::methods order). Vertices are
  // not kept.
  std::vector<std::vector<MethodOutcome>> outcomes;
};

struct EvaluationResult {
  std::string setName;
  int trainingSubjects = 0;
  int heldOutSubjects = 0;
  int pcaComponents = 0;
  int checkedComponents = 0;      // leading PCA components of the past-l test (ShapeSpaceCheck)
  int sgplvmLatentDimensions = 0; // 0 without sgplvm
  int sgplvmComponents = 0;       // PCA components in its weight view
  std::uint64_t seed = 0;
  int threads = 1;
  std::vector<MeasurementDefinition> measurements; // the model's, in model order
  std::vector<Method> methods;
  std::vector<ProtocolRun> protocols;
  double trainingSeconds = 0.0; // model + SGPLVM
  double totalSeconds = 0.0;
};

// One method on one protocol, as the reports show it.
struct MethodSummary {
  double meanError = 0.0; // over every (input, measurement) error there is
  std::vector<ErrorStatistics> perMeasurement; // model order; count 0 where never given
  std::optional<DistanceSummary> vertexError;  // pooled over inputs (equal vertex counts)
  double secondsPerBody = 0.0;
  double outsideShare = 0.0;   // share of predictions outside the shape space
  double pastLShare = 0.0;     // ... of them because the projection is past l
  double tooRoughShare = 0.0;  // ... because of roughness
};

// run: in; method: in, the index into EvaluationResult::methods.
MethodSummary summarise(const ProtocolRun& run, std::size_t method);

// Mean absolute error over the given measurements of one outcome (NaN when none is given).
double meanError(const MethodOutcome& outcome);

} // namespace mensura::eval
