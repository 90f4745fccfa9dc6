#pragma once
// A body's plausibility (core/model/Plausibility) as JSON, one schema for the CLI's prediction
// report and the designer's: the figures, then every check with whether it passed and by how
// much. "plausible" is true when every check passed.

#include "core/io/Json.h"
#include "core/model/Plausibility.h"

namespace mensura {

// plausibility: in. Returns {"plausible", "selfIntersections", "largestEdgeStretch",
// "finRatio", "finVertex", "roughness", "roughnessPercentile", "leadingMahalanobis",
// "mahalanobisPercentile", "checks": [{"name", "passed", "detail"}]}.
JsonValue plausibilityToJson(const Plausibility& plausibility);

} // namespace mensura
