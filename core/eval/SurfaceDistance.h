#pragma once
// Signed distance from points to a triangle surface: the evaluation's "how far is each predicted
// vertex from the true body" (paper Fig. 5), without assuming that the prediction has the
// truth's vertex correspondence. The closest point is found with a bounding-volume hierarchy
// over the triangles (median split, exact point-to-triangle distance); the sign comes from the
// angle-weighted pseudo-normal of the closest feature (face, edge or vertex; Baerentzen & Aanaes
// 2005), positive outside. Made once per surface; queries are const and thread-safe.

#include "core/mesh/TriangleMesh.h"

#include <Eigen/Core>
#include <vector>

namespace mensura::eval {

class SurfaceDistance {
public:
  // vertices, faces: in, the surface (counter-clockwise outward faces). Degenerate faces are
  // allowed (they never decide a sign). Throws std::invalid_argument for no face, an index out
  // of range or a non-finite coordinate.
  SurfaceDistance(Vertices vertices, Faces faces);

  struct Closest {
    double distance = 0.0;    // signed: > 0 outside, < 0 inside
    Eigen::Vector3d point;    // the closest point on the surface
    int face = -1;            // the triangle it lies on
  };
  Closest closest(const Eigen::Vector3d& p) const;
  double signedDistance(const Eigen::Vector3d& p) const { return closest(p).distance; }
  // One signed distance per row of `points`.
  Eigen::VectorXd signedDistances(const Vertices& points) const;

private:
  struct Node {
    Eigen::Vector3d lo, hi;
    int first = 0, count = 0; // leaf: triangles order_[first .. first + count)
    int left = -1, right = -1;
  };
  int build(int first, int count);

  Vertices vertices_;
  Faces faces_;
  Vertices faceNormals_;                 // unit (zero for degenerate faces)
  Vertices vertexNormals_;               // angle-weighted pseudo-normals
  std::vector<Eigen::Vector3d> edgeNormals_; // per face corner k: edge (k, k+1), sum of both faces
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

// Of signed distances: mean |d|, root mean square and max |d| (all 0 for none).
struct DistanceSummary {
  double meanAbsolute = 0.0;
  double rms = 0.0;
  double maxAbsolute = 0.0;
};
DistanceSummary summariseDistances(const Eigen::VectorXd& distances);

} // namespace mensura::eval
