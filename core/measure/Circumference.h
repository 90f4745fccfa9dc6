#pragma once
// Circumference as paper §3.1 defines it: slice a body part with a plane, take the polygonal
// chain through a given point (or the one nearest it) and measure the perimeter of the chain's
// convex hull in the plane. Each hull point is a mesh-edge crossing, a convex combination of two
// vertices, so the value is differentiable for fixed combinatorics (sliced edges, hull corners).

#include "core/measure/Linearisation.h"
#include "core/measure/MeasurementDefect.h"
#include "core/measure/PlaneSlice.h"
#include "core/mesh/TriangleMesh.h"

#include <array>
#include <optional>
#include <vector>

namespace mensura {

struct CircumferenceHull {
  std::vector<SurfacePoint> corners; // hull corners, counter-clockwise about the plane normal
  double perimeter = 0.0;            // sum of |corners[i + 1] - corners[i]|, closed
  int chainCount = 0;                // chains in the slice (the hull is of the chosen one)
  int loopCount = 0;                 // chains of real length (not a touching point)
  bool closedChain = false;          // the chosen chain is a closed loop
  double distanceToNear = 0.0;       // from `near` to the chosen chain
};

// The hull of the chain of slicePlane(domain, vertices, plane) nearest `near` (distance 0 when
// the chain passes through it). Chains of zero length (the plane touching a vertex whose
// neighbours are all below) are taken only when there is no other. No chain: an empty hull with
// perimeter 0. Thread-safe.
CircumferenceHull circumferenceHull(const SliceDomain& domain, const Vertices& vertices,
                                    const Plane& plane, const Eigen::Vector3d& near);

// Whether the hull measures a girth of the part: the slice must be one closed loop through the
// measurement's point (`near`, a vertex the plane passes through). wholeMesh: the domain is the
// whole mesh rather than one part, where other loops (other limbs) are expected and allowed.
MeasurementDefect girthDefect(const CircumferenceHull& hull, bool wholeMesh);

// The hull's corners as the segments of paper §4: corner i to corner i + 1, closed.
Linearisation hullLinearisation(const CircumferenceHull& hull, const Vertices& vertices);

// Where the plane comes from in a measurement: through vertex `point`, with a fixed normal or
// normal = V[normalAxis[1]] - V[normalAxis[0]] on the measured mesh.
struct VertexPlane {
  int point = 0;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();
  std::optional<std::array<int, 2>> normalAxis;

  Plane on(const Vertices& vertices) const;
};

// Exact d perimeter / d V for fixed combinatorics (which edges are crossed, which crossings are
// hull corners): each corner slides along its edge as the vertices move, the plane follows
// V[point], and, with normalAxis, turns with its two landmarks. Sorted by vertex, one entry each.
VertexGradient circumferenceGradient(const CircumferenceHull& hull, const Vertices& vertices,
                                     const VertexPlane& plane);

// A one-off circumference on any mesh: the whole mesh sliced by the plane through `point` (any
// position, not only a vertex) with `normal`, the chain nearest `point`. For
// `mensura-cli measure --circumference`. Throws std::invalid_argument if the normal is zero or
// not finite, the point not finite, or the plane misses the mesh.
struct AdHocCircumference {
  double perimeter = 0.0;
  std::vector<Eigen::Vector3d> corners; // hull corners, counter-clockwise about the normal
  int chainCount = 0;
  bool closedChain = false;
};
AdHocCircumference measureCircumference(const TriangleMesh& mesh, const Eigen::Vector3d& point,
                                        const Eigen::Vector3d& normal);

} // namespace mensura
