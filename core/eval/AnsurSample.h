#pragma once
// The `meas` protocol's inputs: tape measurements of real people, ANSUR II rows (6,068 US Army
// soldiers) read through each measurement's ANSUR column (MeasurementDefinition::ansurColumn, else
// the catalogue's in core/model/BodyMeasurements.h). Measurements without a column stay
// unset: the methods infer them, and the errors are reported on the mapped ones only. Rows are
// picked by a seeded shuffle, women and men in the training set's proportion.

#include "core/fit/Prediction.h"
#include "core/measure/MeasurementDefinition.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mensura::eval {

struct AnsurSample {
  std::string source; // "ANSUR II FEMALE Public.csv row 17" (row 1 = the first after the header)
  std::string sex;    // "female" or "male"
  Targets targets;    // one entry per measurement of the set; nullopt where no column maps
};

// The measurements of `set` that have an ANSUR II column.
std::vector<bool> ansurMapped(const MeasurementSet& set);

// folder:      in, the ANSUR II folder with "ANSUR II FEMALE Public.csv" and "... MALE ..."
// set:         in, the model's measurement set (at least one measurement must map)
// femaleShare: in, [0, 1], the share of women among the training subjects
// count:       in, rows to pick (at most the file sizes)
// Throws InputError naming the file for a missing or malformed file or too few rows, and when no
// measurement of the set maps to an ANSUR column.
std::vector<AnsurSample> sampleAnsurRows(const std::filesystem::path& folder,
                                         const MeasurementSet& set, double femaleShare, int count,
                                         std::uint64_t seed);

} // namespace mensura::eval
