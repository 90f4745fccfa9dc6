#include "ui/Report.h"

#include "core/io/Json.h"
#include "core/io/PlausibilityJson.h"

#include <cstdio>

namespace mensura::ui {

Report makeReport(const Model& model, const PredictionResult& result, const Design& design) {
  Report report;
  report.design = design;
  report.method = toString(result.method);
  report.mahalanobis = result.mahalanobis;
  report.plausibility = result.plausibility;
  report.milliseconds =
      result.featureAnalysis.milliseconds + result.stage1.milliseconds + result.stage2.milliseconds;
  for (std::size_t i = 0; i < result.measurements.size(); ++i) {
    const MeasurementDefinition& d = model.measurementSet.measurements.at(i);
    const MeasurementOutcome& o = result.measurements[i];
    report.rows.push_back(
        {d.name, d.label, o.target, o.afterFeatureAnalysis, o.afterStage1, o.achieved, o.inferred});
  }
  return report;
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

std::string reportToCsv(const Report& report, LengthUnit unit) {
  const std::string u = symbol(unit);
  const int d = displayDecimals(unit) + 1;
  std::string out = "measurement,label,source,target_" + u + ",feature_analysis_" + u + ",stage1_" +
                    u + ",achieved_" + u + ",error_mm,error_percent\n";
  for (const ReportRow& r : report.rows) {
    const auto in = [&](double mm) { return number(fromMillimetres(mm, unit), d); };
    out += csvText(r.name) + "," + csvText(r.label) + "," + (r.inferred ? "inferred" : "set") +
           "," + in(r.target) + "," + in(r.afterFeatureAnalysis) + "," + in(r.afterStage1) + "," +
           in(r.achieved) + "," + number(r.error(), 3) + "," +
           number(r.target > 0 ? 100.0 * r.error() / r.target : 0.0, 3) + "\n";
  }
  return out;
}

JsonValue reportToJson(const Report& report) {
  JsonValue root = JsonValue::object();
  root.set("format", "mensura-report");
  root.set("version", 1);
  root.set("units", "mm");
  root.set("method", report.method);
  root.set("mahalanobis", report.mahalanobis);
  root.set("milliseconds", report.milliseconds);
  root.set("plausibility", plausibilityToJson(report.plausibility));
  root.set("design", designToJson(report.design));
  JsonValue rows = JsonValue::array();
  for (const ReportRow& r : report.rows) {
    JsonValue row = JsonValue::object();
    row.set("name", r.name);
    row.set("label", r.label);
    row.set("source", r.inferred ? "inferred" : "set");
    row.set("target", r.target);
    row.set("afterFeatureAnalysis", r.afterFeatureAnalysis);
    row.set("afterStage1", r.afterStage1);
    row.set("achieved", r.achieved);
    row.set("error", r.error());
    rows.push(std::move(row));
  }
  root.set("measurements", std::move(rows));
  return root;
}

} // namespace mensura::ui
