#include "core/mesh/MeshTopology.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace mensura {

MeshTopology::MeshTopology(const Faces& faces, int vertexCount) {
  const int faceCount = static_cast<int>(faces.rows());
  if (vertexCount < 0) vertexCount = faces.size() > 0 ? faces.maxCoeff() + 1 : 0;
  for (int f = 0; f < faceCount; ++f)
    for (int k = 0; k < 3; ++k)
      if (faces(f, k) < 0 || faces(f, k) >= vertexCount)
        throw std::invalid_argument("face " + std::to_string(f) + " refers to vertex " +
                                    std::to_string(faces(f, k)) + " of " +
                                    std::to_string(vertexCount));

  // Every face corner contributes one half-edge; sorting them by (min, max) vertex groups the
  // copies of each undirected edge, which then gets one id.
  struct HalfEdge {
    std::uint64_t key; // (min << 32) | max
    int face;
    int corner;
  };
  std::vector<HalfEdge> halves;
  halves.reserve(static_cast<std::size_t>(faceCount) * 3);
  for (int f = 0; f < faceCount; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = faces(f, k), b = faces(f, (k + 1) % 3);
      const auto lo = static_cast<std::uint64_t>(std::min(a, b));
      const auto hi = static_cast<std::uint64_t>(std::max(a, b));
      halves.push_back({(lo << 32) | hi, f, k});
    }
  std::sort(halves.begin(), halves.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.key != y.key ? x.key < y.key : x.face < y.face;
  });

  faceEdges_.assign(static_cast<std::size_t>(faceCount), {-1, -1, -1});
  edgeFaceOffsets_.push_back(0);
  for (std::size_t i = 0; i < halves.size(); ++i) {
    if (i == 0 || halves[i].key != halves[i - 1].key) {
      if (i > 0) edgeFaceOffsets_.push_back(static_cast<int>(edgeFaces_.size()));
      edges_.push_back(
          {static_cast<int>(halves[i].key >> 32), static_cast<int>(halves[i].key & 0xffffffffu)});
    }
    const int e = static_cast<int>(edges_.size()) - 1;
    faceEdges_[static_cast<std::size_t>(halves[i].face)]
              [static_cast<std::size_t>(halves[i].corner)] = e;
    // A face that repeats an edge (degenerate) is listed once on it.
    if (edgeFaces_.size() == static_cast<std::size_t>(edgeFaceOffsets_.back()) ||
        edgeFaces_.back() != halves[i].face)
      edgeFaces_.push_back(halves[i].face);
  }
  edgeFaceOffsets_.push_back(static_cast<int>(edgeFaces_.size()));
  if (edges_.empty()) edgeFaceOffsets_.assign(1, 0);

  // Vertex -> incident edges by counting sort.
  vertexOffsets_.assign(static_cast<std::size_t>(vertexCount) + 1, 0);
  for (const auto& e : edges_) {
    ++vertexOffsets_[static_cast<std::size_t>(e[0]) + 1];
    ++vertexOffsets_[static_cast<std::size_t>(e[1]) + 1];
  }
  for (std::size_t v = 0; v < static_cast<std::size_t>(vertexCount); ++v)
    vertexOffsets_[v + 1] += vertexOffsets_[v];
  vertexEdges_.resize(edges_.size() * 2);
  vertexNeighbours_.resize(edges_.size() * 2);
  std::vector<int> fill(vertexOffsets_.begin(), vertexOffsets_.end() - 1);
  for (int e = 0; e < edgeCount(); ++e)
    for (int side = 0; side < 2; ++side) {
      const auto v = static_cast<std::size_t>(edges_[static_cast<std::size_t>(e)][side]);
      const auto slot = static_cast<std::size_t>(fill[v]++);
      vertexEdges_[slot] = e;
      vertexNeighbours_[slot] = edges_[static_cast<std::size_t>(e)][1 - side];
    }
}

int MeshTopology::findEdge(int a, int b) const {
  if (a < 0 || b < 0 || a >= vertexCount() || b >= vertexCount()) return -1;
  const auto edgesOfA = incidentEdges(a);
  const auto others = neighbours(a);
  for (std::size_t i = 0; i < others.size(); ++i)
    if (others[i] == b) return edgesOfA[i];
  return -1;
}

} // namespace mensura
