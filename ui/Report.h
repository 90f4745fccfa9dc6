#pragma once
// The designer's measurement report. JSON is core's prediction report
// (core/io/PredictionReport.h) with the design it was made with; CSV is one row per
// measurement in the chosen unit (a mass in kg or lb, as the designer shows it), for a
// spreadsheet.

#include "core/fit/Prediction.h"
#include "core/io/Json.h"
#include "core/model/Model.h"
#include "ui/Design.h"

#include <string>

namespace mensura::ui {

JsonValue reportToJson(const Model& model, const PredictionResult& result, const Design& design);
std::string reportToCsv(const Model& model, const PredictionResult& result, LengthUnit unit);

} // namespace mensura::ui
