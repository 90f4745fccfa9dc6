#pragma once
// The body measurement set that every population defines on its own template and that the
// sliders show: the paper's measurements (§5.3, Table 3) plus the ones designers use. Names
// follow ISO 7250 / ANSUR II terms; ansurColumn maps each to the ANSUR II CSV column with the
// same meaning, so an ANSUR row can be used directly as input. ANSUR measures the right side;
// the left-side lengths map to the same column, assuming symmetry.

#include "core/measure/MeasurementDefinition.h"

#include <string>
#include <vector>

namespace mensura {

struct BodyMeasurementInfo {
  std::string name;
  std::string label;
  MeasurementGroup group;
  MeasurementKind kind;
  std::string ansurColumn; // empty: no ANSUR II column measures the same thing
  bool inPaper;            // one of the paper's 34 dimensions (composites count as 4)
  std::string definition;  // how it is taken, in one sentence
};

// In slider order: heights, lengths, circumferences, breadths.
const std::vector<BodyMeasurementInfo>& bodyMeasurementCatalogue();

// The entry with that name, or nullptr.
const BodyMeasurementInfo* findBodyMeasurement(const std::string& name);

} // namespace mensura
