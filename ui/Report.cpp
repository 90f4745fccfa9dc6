#include "ui/Report.h"

#include "core/io/PredictionReport.h"
#include "ui/DisplayValue.h"

#include <cstdio>

namespace mensura::ui {

JsonValue reportToJson(const Model& model, const PredictionResult& result, const Design& design) {
  JsonValue doc = predictionReportToJson(model, design.parameters, result, "designer");
  doc.set("design", designToJson(design));
  return doc;
}

namespace {
std::string csvText(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string quoted = "\"";
  for (const char c : s)
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string number(double v, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}
} // namespace

std::string reportToCsv(const Model& model, const PredictionResult& result, LengthUnit unit) {
  // Each row says its unit: lengths in the chosen one, a mass in kg or lb.
  std::string out = "measurement,label,source,unit,target,feature_analysis,stage1,achieved,"
                    "error,error_percent\n";
  for (std::size_t i = 0; i < result.measurements.size(); ++i) {
    const MeasurementDefinition& d = model.measurementSet.measurements.at(i);
    const MeasurementOutcome& o = result.measurements[i];
    const DisplayScale scale = displayScale(d, unit);
    const auto in = [&](double stored) { return number(stored * scale.perStored, scale.decimals + 1); };
    out += csvText(d.name) + "," + csvText(d.label) + "," + (o.inferred ? "inferred" : "set") +
           "," + scale.symbol.toStdString() + "," + in(o.target) + "," +
           in(o.afterFeatureAnalysis) + "," + in(o.afterStage1) + "," + in(o.achieved) + "," +
           number(o.error() * scale.perStored, scale.decimals + 2) + "," +
           number(o.target > 0 ? 100.0 * o.error() / o.target : 0.0, 3) + "\n";
  }
  return out;
}

} // namespace mensura::ui
