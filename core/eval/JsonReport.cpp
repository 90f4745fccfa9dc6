#include "core/eval/JsonReport.h"

namespace mensura::eval {

JsonValue evaluationJson(const EvaluationResult& result) {
  JsonValue root = JsonValue::object();
  JsonValue& protocols = root.set("protocols", JsonValue::object());
  for (const ProtocolRun& run : result.protocols) {
    JsonValue& p = protocols.set(run.protocol.name(), JsonValue::object());
    for (std::size_t j = 0; j < result.methods.size(); ++j) {
      const MethodSummary s = summarise(run, j);
      JsonValue& m = p.set(toString(result.methods[j]), JsonValue::object());
      m.set("mean_error_mm", s.meanError);
      JsonValue& per = m.set("per_measurement", JsonValue::object());
      for (std::size_t i = 0; i < s.perMeasurement.size(); ++i) {
        const ErrorStatistics& e = s.perMeasurement[i];
        if (e.count == 0) continue;
        JsonValue& v = per.set(result.measurements[i].name, JsonValue::object());
        v.set("mean", e.mean);
        v.set("std", e.std);
        v.set("max", e.max);
      }
      if (s.vertexError) {
        JsonValue& v = m.set("vertex_error_mm", JsonValue::object());
        v.set("mean_abs", s.vertexError->meanAbsolute);
        v.set("rms", s.vertexError->rms);
        v.set("max", s.vertexError->maxAbsolute);
      } else {
        m.set("vertex_error_mm", nullptr);
      }
      m.set("seconds_per_body", s.secondsPerBody);
      m.set("outside_shape_space", s.outsideShare);
    }
  }
  return root;
}

} // namespace mensura::eval
