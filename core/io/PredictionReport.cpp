#include "core/io/PredictionReport.h"

#include "core/fit/PredictionParameterTable.h"
#include "core/io/PlausibilityJson.h"
#include "core/io/PredictionParametersJson.h"
#include "core/model/TargetContradictions.h"

namespace mensura {

namespace {

JsonValue stageToJson(const StageReport& s) {
  JsonValue v = JsonValue::object();
  v.set("ms", s.milliseconds);
  v.set("cpuMs", s.cpuMilliseconds);
  v.set("iterations", s.iterations);
  v.set("finalEnergy", s.finalEnergy);
  v.set("rejected", s.rejected);
  if (s.rejected) v.set("rejectedBecause", s.rejectedBecause);
  if (!s.retriedBecause.empty()) v.set("retriedBecause", s.retriedBecause);
  return v;
}

} // namespace

JsonValue predictionReportToJson(const Model& model, const PredictionParameters& parameters,
                                 const PredictionResult& r, const std::string& input) {
  JsonValue doc = JsonValue::object();
  doc.set("format", predictionReportFormatId);
  doc.set("version", predictionReportFormatVersion);
  doc.set("model", model.name);
  doc.set("input", input);
  doc.set("method", toString(r.method));
  JsonValue& used = doc.set(
      "parameters",
      predictionParametersToJson(parameters, {"l", "lambda", "s", "maxIterations",
                                              "gradientTolerance", "relativeEnergyTolerance",
                                              "lengthTolerance", "misfitShare"}));
  used.set("stage2Solver", toString(parameters.stage2Solver));
  doc.set("units", "mm");
  doc.set("massUnits", "kg");
  JsonValue& list = doc.set("measurements", JsonValue::array());
  for (std::size_t i = 0; i < r.measurements.size(); ++i) {
    const MeasurementOutcome& o = r.measurements[i];
    const MeasurementDefinition& m = model.measurementSet.measurements.at(i);
    JsonValue& e = list.push(JsonValue::object());
    e.set("name", m.name);
    e.set("label", m.label);
    e.set("kind", toString(m.kind()));
    e.set("source", o.inferred ? "inferred" : "set");
    e.set("target", o.target);
    if (o.inferred) e.set("inferredSd", o.inferredSd);
    e.set("afterFeatureAnalysis", o.afterFeatureAnalysis);
    e.set("afterStage1", o.afterStage1);
    e.set("achieved", o.achieved);
    e.set("error", o.error());
    if (o.defect != MeasurementDefect::None) e.set("defect", describe(o.defect));
  }
  JsonValue& stages = doc.set("stages", JsonValue::object());
  stages.set("featureAnalysis", stageToJson(r.featureAnalysis));
  stages.set("stage1", stageToJson(r.stage1));
  stages.set("stage2", stageToJson(r.stage2)).set("lambda", r.stage2.lambda);
  doc.set("milliseconds",
          r.featureAnalysis.milliseconds + r.stage1.milliseconds + r.stage2.milliseconds);
  doc.set("mahalanobis", r.mahalanobis);
  doc.set("plausibility", plausibilityToJson(r.plausibility));
  JsonValue& contradictions = doc.set("contradictions", JsonValue::array());
  Targets given(r.measurements.size());
  for (std::size_t i = 0; i < r.measurements.size(); ++i)
    if (!r.measurements[i].inferred) given[i] = r.measurements[i].target;
  for (const TargetContradiction& c : findTargetContradictions(model, given))
    contradictions.push(c.describe(model, given));
  JsonValue& adjusted = doc.set("adjustedTargets", JsonValue::array());
  for (const TargetAdjustment& a : r.adjustedTargets) {
    JsonValue& e = adjusted.push(JsonValue::object());
    e.set("name", model.measurementSet.measurements.at(std::size_t(a.measurement)).name);
    e.set("given", a.given);
    e.set("fitted", a.fitted);
    e.set("reason", a.reason);
  }
  return doc;
}

} // namespace mensura
