#pragma once
// Heights as ISO 7250 and ANSUR II take them: vertical distances along the up axis, from a
// landmark to the floor (the lowest vertex of the mesh) or between two landmarks.

#include "core/measure/Linearisation.h"

namespace mensura {

// The vertex with the smallest up . V (the first of equals), or -1 for no vertices.
int lowestVertex(const Vertices& vertices, const Eigen::Vector3d& up);

// How far above the floor (mm) a vertex may lie and still be a floor guard: more than any
// single stage moves a sole relative to its lowest vertex, few enough vertices to stay cheap.
inline constexpr double kFloorBand = 3.0;

// |up . (V[top] - V[bottom])| as one segment from bottom to top with axis = up; bottom = -1
// means the floor, lowestVertex(vertices, up), and then floorGuard lists the other vertices
// within kFloorBand of it (ascending). up: in, unit.
Linearisation heightLinearisation(const Vertices& vertices, const Eigen::Vector3d& up, int top,
                                  int bottom);

} // namespace mensura
