#pragma once
// The measurement report of a design: per measurement its target, where the target came from
// (set by the designer or inferred), the value after each stage and the error, plus the design
// it was made with. Exported as CSV (one row per measurement, in the chosen unit) or JSON (mm).

#include "core/fit/Prediction.h"
#include "core/model/Model.h"
#include "ui/Design.h"

#include <string>
#include <vector>

namespace mensura {
class JsonValue;
}

namespace mensura::ui {

struct ReportRow {
  std::string name, label;
  double target = 0, afterFeatureAnalysis = 0, afterStage1 = 0, achieved = 0; // mm
  bool inferred = false;
  double error() const { return achieved - target; }
};

struct Report {
  Design design;
  std::string method;
  double mahalanobis = 0;
  double milliseconds = 0;
  Plausibility plausibility; // of the body (core/model/Plausibility)
  std::vector<ReportRow> rows;
};

Report makeReport(const Model& model, const PredictionResult& result, const Design& design);
std::string reportToCsv(const Report& report, LengthUnit unit);
JsonValue reportToJson(const Report& report);

} // namespace mensura::ui
