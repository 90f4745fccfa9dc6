#pragma once
// Meshes with known answers, for tests and benchmarks: the measurements of these shapes can be
// written down by hand (a ring of the cylinder is a regular n-gon, a grid's shortest edge path
// is counted in steps). Lengths in mm. Y is up (the MeasurementSet default); closed shapes are
// watertight, manifold, with outward counter-clockwise faces.

#include "core/mesh/TriangleMesh.h"

#include <vector>

namespace mensura {

// Closed polygonal rings stacked along +Y, each ring counter-clockwise seen from above, stitched
// with quads (two triangles each) and closed with a fan around one centre vertex at each end.
// rings: in, rings[k] holds the same number (>= 3) of points for every k (at least 2 rings);
// bottomCentre / topCentre: in, the fan centres.
// Vertex order: ring 0 point 0..n-1, ring 1, ..., then bottom centre, then top centre.
TriangleMesh loftedRings(const std::vector<std::vector<Eigen::Vector3d>>& rings,
                         const Eigen::Vector3d& bottomCentre, const Eigen::Vector3d& topCentre);

// Capped cylinder about the Y axis from y = 0 to y = height. Ring k (0 <= k < rings) lies at
// y = height * k / (rings - 1); point j of a ring at angle 2 pi j / segments, at
// (r cos a, y, -r sin a). Vertex (k, j) has index k * segments + j; then bottom and top centre.
TriangleMesh cappedCylinder(double radius, double height, int segments, int rings);

// UV sphere centred at the origin: `stacks` latitude bands (>= 2), `segments` points per ring,
// a single vertex at each pole. Ring k (1 <= k < stacks) lies at polar angle pi * k / stacks.
TriangleMesh uvSphere(double radius, int segments, int stacks);

// Flat grid in the z = 0 plane, normal +Z: (nx + 1) x (ny + 1) vertices, vertex (i, j) at
// (i * spacing, j * spacing, 0) with index j * (nx + 1) + i. Every cell is split along its
// diagonal from (i, j) to (i + 1, j + 1), so the shortest edge path from (0, 0) to (a, b) has
// length spacing * (min(a, b) * sqrt 2 + |a - b|), and from (0, b) to (a, 0) spacing * (a + b).
TriangleMesh flatGrid(int nx, int ny, double spacing);

// Capped prism over a star polygon with `points` tips (>= 3): tips at outerRadius, notches at
// innerRadius between them, extruded along Y from 0 to height with `rings` rings. Point 2m of
// each ring is tip m at angle 2 pi m / points. The convex hull of a cross-section is the regular
// points-gon of outerRadius, shorter than the star's own outline.
TriangleMesh starPrism(int points, double innerRadius, double outerRadius, double height,
                       int rings);

// Axis-aligned box [0, size.x] x [0, size.y] x [0, size.z], every face divided into `divisions`
// squares along each side (a regular lattice on the surface).
TriangleMesh box(const Eigen::Vector3d& size, int divisions);

// The vertices of `mesh` moved by `offset` (same faces).
TriangleMesh translated(const TriangleMesh& mesh, const Eigen::Vector3d& offset);

// One mesh holding both, b's vertex indices shifted by a's vertex count.
TriangleMesh merged(const TriangleMesh& a, const TriangleMesh& b);

// A body-sized test mesh of about `approxVertices` vertices (>= 1000): a capped, 1700 mm tall
// Y-up cylinder whose radius varies smoothly with height and angle (as a torso and its limbs
// do, so its slices are not circles and its geodesics are not straight). Vertex layout as
// cappedCylinder, with bodySizedTestMeshSegments() points per ring.
TriangleMesh bodySizedTestMesh(int approxVertices = 30000);
int bodySizedTestMeshSegments(int approxVertices = 30000);

} // namespace mensura
