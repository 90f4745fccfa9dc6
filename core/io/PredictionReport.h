#pragma once
// The report of one prediction, the same whether `mensura-cli predict --report` or the
// designer's File > Export report writes it (docs/prediction.md, "The report"):
//
//   {"format": "mensura-report", "version": 2, "model", "input", "method", "parameters",
//    "units": "mm", "massUnits": "kg",
//    "measurements": [{"name", "label", "kind", "source": "set" | "inferred", "target",
//                      "inferredSd" (inferred only), "afterFeatureAnalysis", "afterStage1",
//                      "achieved", "error" (achieved - target), "defect" (when there is one)}],
//    "stages": {"featureAnalysis" | "stage1" | "stage2": {"ms", "cpuMs", "iterations",
//               "finalEnergy", "rejected", "rejectedBecause"?, "retriedBecause"?}},
//    "milliseconds", "mahalanobis", "plausibility", "contradictions", "adjustedTargets"}
//
// Lengths are in mm, a body mass in kg. The designer adds its "design". Version 1 was the
// designer's alone (no stages, no kinds); predict's own layout had no format at all.

#include "core/fit/Prediction.h"
#include "core/io/Json.h"
#include "core/model/Model.h"

#include <string>

namespace mensura {

inline constexpr const char* predictionReportFormatId = "mensura-report";
inline constexpr int predictionReportFormatVersion = 2;

// model: in, the model predicted with; parameters: in, as used; result: in;
// input: in, where the targets came from ("M.json", "ANSUR.csv row 3", "designer").
JsonValue predictionReportToJson(const Model& model, const PredictionParameters& parameters,
                                 const PredictionResult& result, const std::string& input);

} // namespace mensura
