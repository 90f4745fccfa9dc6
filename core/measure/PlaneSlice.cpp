#include "core/measure/PlaneSlice.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mensura {

SliceDomain::SliceDomain(const MeshTopology& topology, std::vector<int> faces)
    : faces_(std::move(faces)) {
  std::sort(faces_.begin(), faces_.end());
  faces_.erase(std::unique(faces_.begin(), faces_.end()), faces_.end());
  if (!faces_.empty() && (faces_.front() < 0 || faces_.back() >= topology.faceCount()))
    throw std::invalid_argument(
        "face " + std::to_string(faces_.front() < 0 ? faces_.front() : faces_.back()) +
        " out of range (mesh has " + std::to_string(topology.faceCount()) + " faces)");

  std::vector<int> localEdge(static_cast<std::size_t>(topology.edgeCount()), -1);
  std::vector<int> globalEdges;
  faceEdges_.reserve(faces_.size());
  for (const int f : faces_) {
    std::array<int, 3> local{};
    for (std::size_t k = 0; k < 3; ++k) {
      const int e = topology.faceEdges(f)[k];
      int& slot = localEdge[static_cast<std::size_t>(e)];
      if (slot < 0) {
        slot = static_cast<int>(globalEdges.size());
        globalEdges.push_back(e);
      }
      local[k] = slot;
    }
    faceEdges_.push_back(local);
  }

  for (const int e : globalEdges) {
    vertices_.push_back(topology.edge(e)[0]);
    vertices_.push_back(topology.edge(e)[1]);
  }
  std::sort(vertices_.begin(), vertices_.end());
  vertices_.erase(std::unique(vertices_.begin(), vertices_.end()), vertices_.end());
  const auto localVertex = [&](int v) {
    return static_cast<int>(std::lower_bound(vertices_.begin(), vertices_.end(), v) -
                            vertices_.begin());
  };
  for (const int e : globalEdges) {
    const auto& ends = topology.edge(e);
    edges_.push_back({ends[0], ends[1], localVertex(ends[0]), localVertex(ends[1])});
  }

  // Local faces on each local edge, by counting sort.
  edgeFaceOffsets_.assign(edges_.size() + 1, 0);
  for (const auto& fe : faceEdges_)
    for (std::size_t k = 0; k < 3; ++k)
      if (k == 0 || fe[k] != fe[k - 1]) ++edgeFaceOffsets_[static_cast<std::size_t>(fe[k]) + 1];
  for (std::size_t e = 0; e < edges_.size(); ++e)
    edgeFaceOffsets_[e + 1] += edgeFaceOffsets_[e];
  edgeFaces_.resize(static_cast<std::size_t>(edgeFaceOffsets_.back()));
  std::vector<int> fill(edgeFaceOffsets_.begin(), edgeFaceOffsets_.end() - 1);
  for (std::size_t f = 0; f < faceEdges_.size(); ++f)
    for (std::size_t k = 0; k < 3; ++k)
      if (k == 0 || faceEdges_[f][k] != faceEdges_[f][k - 1])
        edgeFaces_[static_cast<std::size_t>(fill[static_cast<std::size_t>(faceEdges_[f][k])]++)] =
            static_cast<int>(f);
}

std::vector<SliceChain> slicePlane(const SliceDomain& domain, const Vertices& vertices,
                                   const Plane& plane) {
  // Which side each vertex is on (>= 0 counts as above) and where each crossed edge is cut.
  std::vector<double> distance(domain.vertices_.size());
  for (std::size_t i = 0; i < distance.size(); ++i)
    distance[i] = plane.signedDistance(vertices.row(domain.vertices_[i]).transpose());

  std::vector<int> pointOfEdge(domain.edges_.size(), -1);
  std::vector<SurfacePoint> cuts;
  std::vector<int> cutEdges; // the local edge of each cut
  const auto cut = [&](bool zeroIsAbove) {
    const auto above = [&](int local) {
      const double d = distance[static_cast<std::size_t>(local)];
      return zeroIsAbove ? d >= 0.0 : d > 0.0;
    };
    for (std::size_t e = 0; e < domain.edges_.size(); ++e) {
      const auto& edge = domain.edges_[e];
      if (above(edge.localA) == above(edge.localB)) continue;
      const double da = distance[static_cast<std::size_t>(edge.localA)];
      const double db = distance[static_cast<std::size_t>(edge.localB)];
      pointOfEdge[e] = static_cast<int>(cuts.size());
      cuts.push_back({edge.a, edge.b, std::clamp(da / (da - db), 0.0, 1.0)});
      cutEdges.push_back(static_cast<int>(e));
    }
  };
  cut(true);
  // Nothing strictly below: the plane runs along the bottom of the faces (a part cut off at
  // exactly this ring); counting zero as below then finds that loop.
  if (cuts.empty()) cut(false);
  std::vector<SliceChain> chains;
  if (cuts.empty()) return chains;

  // A crossed face has exactly two crossed edges; chains walk from edge to edge across faces.
  const auto otherCut = [&](int face, int edge) {
    for (const int e : domain.faceEdges_[static_cast<std::size_t>(face)])
      if (e != edge && pointOfEdge[static_cast<std::size_t>(e)] >= 0) return e;
    return edge; // a degenerate face crossed twice on the same edge
  };
  const auto facesOf = [&](int edge) {
    const auto e = static_cast<std::size_t>(edge);
    return std::span<const int>(
        domain.edgeFaces_.data() + domain.edgeFaceOffsets_[e],
        static_cast<std::size_t>(domain.edgeFaceOffsets_[e + 1] - domain.edgeFaceOffsets_[e]));
  };
  std::vector<char> visited(domain.faceEdges_.size(), 0);
  const auto nextFace = [&](int edge) {
    for (const int f : facesOf(edge))
      if (!visited[static_cast<std::size_t>(f)]) return f;
    return -1;
  };
  const auto walk = [&](int startEdge, int face) {
    SliceChain chain;
    chain.points.push_back(
        cuts[static_cast<std::size_t>(pointOfEdge[static_cast<std::size_t>(startEdge)])]);
    for (int edge = startEdge; face >= 0;) {
      visited[static_cast<std::size_t>(face)] = 1;
      edge = otherCut(face, edge);
      if (edge == startEdge) {
        chain.closed = true;
        break;
      }
      chain.points.push_back(
          cuts[static_cast<std::size_t>(pointOfEdge[static_cast<std::size_t>(edge)])]);
      face = nextFace(edge);
    }
    chains.push_back(std::move(chain));
  };

  // Open chains first, from the crossed edges on the domain's boundary, so that none is started
  // in its middle; then the closed loops that remain. Only crossed edges are visited, so this
  // costs the slice, not the domain.
  for (const int e : cutEdges)
    if (facesOf(e).size() == 1)
      if (const int f = nextFace(e); f >= 0) walk(e, f);
  for (const int e : cutEdges)
    if (const int f = nextFace(e); f >= 0) walk(e, f);
  return chains;
}

} // namespace mensura
