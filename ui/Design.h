#pragma once
// A designer's work, as saved in a design file (JSON, "*.mensura-design.json"): the pinned
// measurement targets (by measurement name, in mm), the prediction parameters and the display
// unit. Unpinned measurements are not stored: they are inferred again from the pinned ones.
//
//   {"format": "mensura-design", "version": 1, "model": "builtin", "unit": "cm",
//    "parameters": {"method": "full", "l": 3, "lambda": 0.1, "s": 3, "maxIterations": 100},
//    "targets": {"stature": 1755, "waist_circumference": 820}}

#include "core/fit/Prediction.h"
#include "core/fit/PredictionParameterTable.h" // the method names, for the users of designs
#include "core/common/LengthUnit.h"
#include "core/io/DesignFormat.h"

#include <filesystem>
#include <map>
#include <string>

namespace mensura {
class JsonValue;
struct JsonDocument;
struct MeasurementSet;
} // namespace mensura

namespace mensura::ui {

struct Design {
  std::string model;                     // name of the model it was made with (informative)
  std::map<std::string, double> targets; // pinned measurement name -> target in mm
  PredictionParameters parameters;
  LengthUnit unit = LengthUnit::Centimetre;

  friend bool operator==(const Design&, const Design&);
};

JsonValue designToJson(const Design& design);
// Throws InputError naming the document's source, the line and what is wrong (unknown format,
// a newer version, a target that is not a positive number, a parameter outside the range of
// core/fit/PredictionParameterTable.h).
Design designFromJson(const JsonDocument& document);

void writeDesignFile(const std::filesystem::path& path, const Design& design);
// A design file; or a measurements file (core/io/MeasurementTargetsFile: a targets file or
// what mensura-cli measure --json writes), read as a design that pins those measurements,
// its names resolved on `set` (ISO terms too) and its unit kept where it is a tape unit.
// path: in. set: in, the open model's measurements; without one a measurements file is refused.
Design readDesignFile(const std::filesystem::path& path, const MeasurementSet* set = nullptr);

} // namespace mensura::ui
