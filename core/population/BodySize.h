#pragma once
// Catches a set in the wrong unit before it trains: bodies left in metres (or centimetres, or
// inches) in a set declared in millimetres are 1.7 "mm" tall, measure nonsense and would only
// be noticed much later. A body's height here is its extent along the set's up axis (the
// floor to the crown: what stature measures); adults and children from 300 mm to 3 m pass.

#include "core/mesh/TriangleMesh.h"
#include "core/model/TrainingSet.h"

#include <string>

namespace mensura {

inline constexpr double minimumBodyHeight = 300.0;  // mm: below any person standing
inline constexpr double maximumBodyHeight = 3000.0; // mm: above any person

// Extent of `vertices` along `up` (unit), in the vertices' own unit.
double bodyHeight(const Vertices& vertices, const Eigen::Vector3d& up);

// Throws InputError(source, ...) unless the body's height is within the limits, saying how tall
// it is, which unit it was probably made in and how to fix it.
// source: in, the file (or set) named in the message; body: in, what it is ("subject 'c2'").
void requirePlausibleBodySize(const std::string& source, const std::string& body,
                              const Vertices& vertices, const Eigen::Vector3d& up);

// The same for the template and every subject of `set`; the message names the first bad one
// and how many more there are. source: in, the set's folder or manifest.
void requirePlausibleBodySizes(const std::string& source, const TrainingSet& set);

} // namespace mensura
