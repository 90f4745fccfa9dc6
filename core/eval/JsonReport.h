#pragma once
// The evaluation's machine-readable report (documented in docs/evaluation.md):
//   {"protocols": {"<protocol>": {"<method>": {
//       "mean_error_mm": x,
//       "per_measurement": {"<name>": {"mean": .., "std": .., "max": ..}},
//       "vertex_error_mm": {"mean_abs": .., "rms": .., "max": ..} | null,
//       "seconds_per_body": ..,
//       "outside_shape_space": ..}}}}
// Protocols and methods appear in the order they were run; measurements in model order, only
// those given to the methods (on `meas`, the ones with an ANSUR II column). outside_shape_space
// is a share in [0, 1].

#include "core/eval/EvaluationResult.h"
#include "core/io/Json.h"

namespace mensura::eval {

JsonValue evaluationJson(const EvaluationResult& result);

} // namespace mensura::eval
