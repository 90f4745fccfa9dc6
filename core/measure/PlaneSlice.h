#pragma once
// Slicing a set of faces with a plane into polygonal chains (paper §3.1). Every chain point is
// the crossing of a mesh edge with the plane, a SurfacePoint on that edge.
//
// Robustness: a vertex counts as above the plane when its signed distance is >= 0, so a vertex
// exactly on the plane is never "on" it; an edge is crossed when its ends are on different
// sides, and every face is then crossed on exactly 0 or 2 edges. Chains thus neither break nor
// double where the plane passes exactly through vertices (a cylinder cut at a ring): such a vertex
// shows up as a point with t = 0 or 1 on each crossed edge around it. Only when that finds no
// crossing at all (the plane runs exactly along the bottom of the faces, e.g. the lower boundary
// ring of a body part) does zero count as below instead.

#include "core/measure/Linearisation.h"
#include "core/mesh/MeshTopology.h"

#include <array>
#include <span>
#include <vector>

namespace mensura {

struct Plane {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY(); // need not be unit; must not be zero

  double signedDistance(const Eigen::Vector3d& x) const { return normal.dot(x - origin); }
};

struct SliceChain {
  std::vector<SurfacePoint>
      points;          // in order along the chain; a on the lower-index end of its edge
  bool closed = false; // closed loop; else it ends on the faces' boundary
};

// A set of faces prepared for slicing: its edges, and which of its faces meet at each, in local
// numbering. Built once per body part; immutable, so shared by all threads.
class SliceDomain {
public:
  // topology: in, the mesh's; faces: in, face indices into it (duplicates are ignored).
  // Throws std::invalid_argument for a face index out of range.
  SliceDomain(const MeshTopology& topology, std::vector<int> faces);

  const std::vector<int>& faces() const { return faces_; }
  const std::vector<int>& vertices() const { return vertices_; } // global ids, sorted

private:
  friend std::vector<SliceChain> slicePlane(const SliceDomain&, const Vertices&, const Plane&);

  std::vector<int> faces_;    // global face ids, sorted
  std::vector<int> vertices_; // global vertex ids used by faces_, sorted
  struct Edge {
    int a, b;           // global vertex ids, a < b
    int localA, localB; // their positions in vertices_
  };
  std::vector<Edge> edges_;
  std::vector<std::array<int, 3>> faceEdges_;    // local edge ids of each local face
  std::vector<int> edgeFaceOffsets_, edgeFaces_; // local faces on each local edge (CSR)
};

// The chains where `plane` cuts `domain` on `vertices`: closed loops and open chains ending at the
// domain's boundary. Empty when the plane misses. Thread-safe.
std::vector<SliceChain> slicePlane(const SliceDomain& domain, const Vertices& vertices,
                                   const Plane& plane);

} // namespace mensura
