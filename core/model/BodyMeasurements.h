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
  // The term of ISO 8559-1 (garment sizing) and ISO 7250-1 (technological design) that measures
  // the same thing or nearly (the definition says where Mensura's landmark differs), or "".
  std::string iso8559 = {};
  std::string iso7250 = {};
  std::vector<std::string> isoAliases = {}; // further names people use ("inseam", "bust girth")
};

// In slider order: heights, lengths, circumferences, breadths, then the body mass (which the
// panel shows first).
const std::vector<BodyMeasurementInfo>& bodyMeasurementCatalogue();

// The entry with that name, or nullptr.
const BodyMeasurementInfo* findBodyMeasurement(const std::string& name);

// A name as people write it, for comparing: lower case, every run of other characters than
// letters and digits one '_', none at either end ("Inside-leg length" -> "inside_leg_length").
std::string normalisedMeasurementName(const std::string& text);

// The entries that an ISO term or alias names (normalised), in catalogue order: none, one, or
// a left and right pair ("foot length" names both feet, as ANSUR's one column does).
std::vector<const BodyMeasurementInfo*> findByIsoName(const std::string& text);

} // namespace mensura
