#pragma once
// The connectivity of a triangle mesh, built once per topology and shared read-only: unique
// edges, vertex -> incident edges and neighbours, edge -> faces, face -> edges. Adjacency lists
// are compressed (CSR: one offsets array, one flat array) so that a 30k-vertex body costs a few
// flat arrays rather than tens of thousands of small vectors.

#include "core/mesh/TriangleMesh.h"

#include <array>
#include <span>
#include <vector>

namespace mensura {

class MeshTopology {
public:
  // faces: in, 0-based vertex indices (must be >= 0);
  // vertexCount: in, number of vertices, or -1 for (largest index in faces) + 1.
  // Throws std::invalid_argument for a negative index or one >= vertexCount.
  explicit MeshTopology(const Faces& faces, int vertexCount = -1);

  int vertexCount() const { return static_cast<int>(vertexOffsets_.size()) - 1; }
  int edgeCount() const { return static_cast<int>(edges_.size()); }
  int faceCount() const { return static_cast<int>(faceEdges_.size()); }

  // Edge e joins edge(e)[0] < edge(e)[1].
  const std::array<int, 2>& edge(int e) const { return edges_[static_cast<std::size_t>(e)]; }

  // Edges around vertex v, and the vertex at the other end of each (same order).
  std::span<const int> incidentEdges(int v) const { return slice(vertexEdges_, vertexOffsets_, v); }
  std::span<const int> neighbours(int v) const {
    return slice(vertexNeighbours_, vertexOffsets_, v);
  }

  // Faces on edge e: two on a closed manifold, one on a boundary, more where non-manifold.
  std::span<const int> edgeFaces(int e) const { return slice(edgeFaces_, edgeFaceOffsets_, e); }

  // faceEdges(f)[k] joins corners k and (k + 1) % 3 of face f.
  const std::array<int, 3>& faceEdges(int f) const {
    return faceEdges_[static_cast<std::size_t>(f)];
  }

  // The edge joining a and b, or -1.
  int findEdge(int a, int b) const;

  bool isBoundaryEdge(int e) const { return edgeFaces(e).size() == 1; }

private:
  static std::span<const int> slice(const std::vector<int>& values, const std::vector<int>& offsets,
                                    int i) {
    const auto k = static_cast<std::size_t>(i);
    return {values.data() + offsets[k], static_cast<std::size_t>(offsets[k + 1] - offsets[k])};
  }

  std::vector<std::array<int, 2>> edges_;
  std::vector<int> vertexOffsets_, vertexEdges_, vertexNeighbours_;
  std::vector<int> edgeFaceOffsets_, edgeFaces_;
  std::vector<std::array<int, 3>> faceEdges_;
};

} // namespace mensura
