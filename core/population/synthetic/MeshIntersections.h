#pragma once
// Pairs of triangles of one mesh that intersect: an edge of one crosses the other (Moller-
// Trumbore, strictly inside both), for triangles that share no vertex, found through a hash
// grid of their bounding boxes. Used by the fitter to move limbs apart and by the tests.

#include "core/mesh/TriangleMesh.h"

#include <array>
#include <functional>
#include <vector>

namespace mensura::synth {

// vertices, faces: in
// consider:        in, optional: only pairs (s, t) for which consider(s, t) holds are tested
// maxPairs:        in, stop after this many
// Returns pairs (s < t) of face indices.
std::vector<std::array<int, 2>> intersectingTriangles(
    const Vertices& vertices, const Faces& faces,
    const std::function<bool(int, int)>& consider = {}, int maxPairs = 10);

} // namespace mensura::synth
