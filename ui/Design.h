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

#include <filesystem>
#include <map>
#include <string>

namespace mensura {
class JsonValue;
struct JsonDocument;
} // namespace mensura

namespace mensura::ui {

inline constexpr const char* designFormatId = "mensura-design";
inline constexpr int designFormatVersion = 1;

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
Design readDesignFile(const std::filesystem::path& path);

} // namespace mensura::ui
