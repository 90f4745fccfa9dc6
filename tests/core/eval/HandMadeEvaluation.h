#pragma once
// A hand-made evaluation result with known numbers, for the tests of the summaries and the
// reports: two measurements, methods fa and full; `close` with two inputs, `real` with two (and
// vertex errors against their truths).
#include "core/eval/EvaluationResult.h"

#include <cmath>
#include <limits>

namespace mensura::eval::test {

inline constexpr double nan = std::numeric_limits<double>::quiet_NaN();

inline MethodOutcome outcome(Method method, std::vector<double> errors, double seconds,
                             bool pastL,
                             std::optional<DistanceSummary> vertexError = std::nullopt) {
  MethodOutcome o;
  o.method = method;
  o.absoluteErrors = std::move(errors);
  o.achieved = Eigen::VectorXd::Zero(Eigen::Index(o.absoluteErrors.size()));
  o.seconds = seconds;
  o.verdict.pastL = pastL;
  o.vertexError = vertexError;
  return o;
}

inline mensura::MeasurementDefinition definition(std::string name, std::string label) {
  mensura::MeasurementDefinition m;
  m.name = std::move(name);
  m.label = std::move(label);
  m.shape = mensura::HeightDefinition{0, -1};
  return m;
}

inline EvaluationResult handMade() {
  EvaluationResult r;
  r.setName = "hand";
  r.trainingSubjects = 10;
  r.heldOutSubjects = 2;
  r.pcaComponents = 9;
  r.checkedComponents = 4;
  r.measurements = {definition("stature", "Stature"), definition("waist", "Waist")};
  r.methods = {Method::FeatureAnalysis, Method::Full};
  ProtocolRun close;
  close.protocol = parseProtocols("close").front();
  close.inputs.resize(2);
  close.outcomes = {{outcome(Method::FeatureAnalysis, {1.0, 3.0}, 0.01, false),
                     outcome(Method::Full, {0.1, 0.3}, 1.0, true)},
                    {outcome(Method::FeatureAnalysis, {2.0, 6.0}, 0.03, false),
                     outcome(Method::Full, {0.2, nan}, 3.0, false)}};
  ProtocolRun real;
  real.protocol = parseProtocols("real").front();
  real.inputs.resize(2);
  real.outcomes = {
      {outcome(Method::FeatureAnalysis, {4.0, 8.0}, 0.02, false, DistanceSummary{2, 3, 10}),
       outcome(Method::Full, {0.004, 1.0}, 2.0, false, DistanceSummary{1, 2, 5})},
      {outcome(Method::FeatureAnalysis, {6.0, 12.0}, 0.02, false, DistanceSummary{4, 4, 7}),
       outcome(Method::Full, {0.002, 3.0}, 2.0, false, DistanceSummary{3, 2, 6})}};
  r.protocols = {close, real};
  return r;
}


} // namespace mensura::eval::test
