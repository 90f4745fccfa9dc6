#pragma once
// Pairs of triangles of one mesh that intersect: an edge of one crosses the other (Moller-
// Trumbore, strictly inside both), for triangles that share no vertex, found through a grid
// of their bounding boxes; and the relaxation that removes small folds.

#include "core/mesh/MeshTopology.h"
#include "core/mesh/TriangleMesh.h"

#include <array>
#include <functional>
#include <vector>

namespace mensura {

// vertices, faces: in
// consider:        in, optional: only pairs (s, t) for which consider(s, t) holds are tested
// maxPairs:        in, stop after this many
// Returns pairs (s < t) of face indices.
std::vector<std::array<int, 2>> intersectingTriangles(
    const Vertices& vertices, const Faces& faces,
    const std::function<bool(int, int)>& consider = {}, int maxPairs = 10);

// Relaxes the vertices around intersecting triangles (and their one-ring) towards the centroid
// of their neighbours, three passes a round, until none intersect: a fold where two surfaces
// nearly touch opens, and nothing else moves. vertices: in/out; faces, topology: in, of the
// mesh. Returns false if intersections remain after maxRounds.
bool untangle(Vertices& vertices, const Faces& faces, const MeshTopology& topology,
              int maxRounds = 20);

} // namespace mensura
