#include "core/io/PlausibilityJson.h"

namespace mensura {

JsonValue plausibilityToJson(const Plausibility& p) {
  JsonValue out = JsonValue::object();
  out.set("plausible", p.plausible());
  out.set("selfIntersections", p.selfIntersections);
  out.set("largestEdgeStretch", p.largestEdgeStretch);
  out.set("finRatio", p.finRatio);
  out.set("finVertex", p.finVertex);
  out.set("roughness", p.roughness);
  out.set("roughnessPercentile", p.roughnessPercentile);
  out.set("leadingMahalanobis", p.leadingMahalanobis);
  out.set("mahalanobisPercentile", p.mahalanobisPercentile);
  JsonValue& checks = out.set("checks", JsonValue::array());
  for (const PlausibilityCheck& c : p.checks) {
    JsonValue& check = checks.push(JsonValue::object());
    check.set("name", c.name);
    check.set("passed", c.passed);
    check.set("detail", c.detail);
  }
  return out;
}

} // namespace mensura
