#pragma once
// Prediction parameters in a JSON file (a design's "parameters" object):
//   {"method": "full", "l": 3, "lambda": 0.1, "s": 3, "maxIterations": 100}
// Names and ranges are those of core/fit/PredictionParameterTable.h, so a file accepts exactly
// what the predictor, the CLI and the designer's panel accept.

#include "core/fit/Prediction.h"
#include "core/io/Json.h"

#include <initializer_list>
#include <string_view>

namespace mensura {

// node:       in, the object
// fields:     in, the table names (and "method") the file may hold; any other key is refused
// parameters: in/out, the fields present are replaced, the others kept
// Throws InputError naming the file, the line and the field: an unknown key, a method other
// than fa, pca or full, a value outside the table's range ("must be a whole number from 1 to
// 100").
void readPredictionParameters(const JsonNode& node, std::initializer_list<std::string_view> fields,
                              PredictionParameters& parameters);

// The `fields` of `parameters` as a JSON object ("method" as its name).
JsonValue predictionParametersToJson(const PredictionParameters& parameters,
                                     std::initializer_list<std::string_view> fields);

} // namespace mensura
