#pragma once
// The measurement-definition file (measurements.json) <-> MeasurementSet: named landmarks
// (vertex indices), named body parts (face sets as sorted index ranges) and the measurements,
// which refer to landmarks and parts by name. The format is documented in
// docs/training-set-format.md. The up and front axes are not part of this file: they belong to
// the training-set manifest, which TrainingSetFile applies.

#include "core/common/Limits.h"
#include "core/io/Json.h"
#include "core/measure/MeasurementDefinition.h"

#include <filesystem>
#include <optional>

namespace mensura {

inline constexpr const char* measurementSetFormatId = "mensura-measurements";
inline constexpr int measurementSetFormatVersion = 1;

// The counts of the template the definitions are made for.
struct TopologySize {
  int vertexCount = 0;
  int faceCount = 0;
};

// doc:      in, a parsed measurements.json
// topology: in, optional; when given, every landmark and part index must be in range
// limits:   in, maxLandmarks, maxBodyParts, maxMeasurements; maxFaces bounds the part sizes
// Returns the set with `up` and `front` at their defaults. Throws InputError naming the file,
// the line and the offending entry: an unknown kind, a measurement naming a missing landmark or
// part, an index out of range, a duplicate name, a zero normal, a limit exceeded.
MeasurementSet parseMeasurementSet(const JsonDocument& doc,
                                   std::optional<TopologySize> topology = std::nullopt,
                                   const Limits& limits = defaultLimits);
MeasurementSet readMeasurementSetFile(const std::filesystem::path& file,
                                      std::optional<TopologySize> topology = std::nullopt,
                                      const Limits& limits = defaultLimits);

// The document for `set`. A vertex that some landmark names is written by that name (the first
// in name order), any other by its index. Parts are written as compact index ranges.
// Throws std::invalid_argument if a measurement refers to a part that does not exist.
JsonValue measurementSetToJson(const MeasurementSet& set);
// Writes measurementSetToJson(set) atomically.
void writeMeasurementSetFile(const std::filesystem::path& file, const MeasurementSet& set);

// Face sets as JSON: sorted, unique indices <-> [[first, last], single, ...] (inclusive ranges).
JsonValue indexRangesToJson(const std::vector<int>& sortedIndices);
// Accepts ranges in any order, possibly overlapping; returns sorted, unique indices.
// count: in, indices must be below it; maxTotal: in, refuse ranges that expand past it.
std::vector<int> indexRangesFromJson(const JsonNode& node, std::size_t count, std::size_t maxTotal,
                                     std::string_view ofWhat);

} // namespace mensura
