#pragma once
// Geodesic distance as paper §3.1 takes it: the shortest path between two vertices on the edge
// graph, edges weighted by their Euclidean length.

#include "core/mesh/MeshTopology.h"
#include "core/mesh/TriangleMesh.h"

#include <optional>
#include <vector>

namespace mensura {

struct EdgePath {
  std::vector<int> vertices; // from, ..., to
  std::vector<int> edges;    // edges[i] joins vertices[i] and vertices[i + 1] (topology ids)
  double length = 0.0;       // sum of the edge lengths, in path order
};

// Shortest edge path from `from` to `to` on `vertices` (rows matching the topology).
// Dijkstra ordered by distance so far plus the straight-line distance to `to` (A*): exact,
// because a straight line never exceeds an edge path, and it stops as soon as `to` is settled,
// so it visits a neighbourhood of the path rather than the whole mesh. Returns nullopt when
// `to` cannot be reached. Thread-safe (per-thread scratch).
std::optional<EdgePath> shortestEdgePath(const MeshTopology& topology, const Vertices& vertices,
                                         int from, int to);

} // namespace mensura
