#pragma once
// Girths stage 1 left short or long, met by widening or narrowing their body parts smoothly
// about each slice before stage 2. Stage 2 meets a girth through its hull's corners, which lie
// on one line around the body: from 40-60 mm short (ANSUR men's hips on a small model) its
// smoothness term lets a ridge out along that line, a fin, at every weight. Here each part's
// cross-sections are scaled about the slice's centre, fully at the plane and fading to none a
// radius above and below it (cos^2), so a hip grows as a hip does and stage 2 is left a few mm.
// Heights and lengths along the plane normal do not change; the scalings of girths near each
// other (waist, hip, thigh) are found together.

#include "core/measure/MeasurementDefinition.h"
#include "core/measure/Measurer.h"
#include "core/mesh/MeshTopology.h"
#include "core/mesh/TriangleMesh.h"

#include <utility>
#include <vector>

namespace mensura {

// vertices: in, a body whose given girths are sound (closed loops); faces, set, measurer,
//           topology: in, of the model;
// girths:   in, (measurement index, target in mm) of given circumferences;
// Returns the body with each girth's part scaled about its slice so that the girths meet their
// targets (to 0.1 mm or 10 rounds); the body itself when there is nothing to scale.
Vertices scaleGirths(const Vertices& vertices, const Faces& faces, const MeasurementSet& set,
                     const Measurer& measurer, const MeshTopology& topology,
                     const std::vector<std::pair<int, double>>& girths);

} // namespace mensura
