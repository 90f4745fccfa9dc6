#pragma once
// Gradients of sums of segment lengths, the building block of every measurement's derivative.

#include "core/measure/Linearisation.h"

namespace mensura {

// d/dV of the sum of lin.segmentLength(s, vertices) over lin.segments, with every SurfacePoint's
// vertices and weight t held fixed (exact for Euclidean, geodesic, composite and height
// measurements; circumferences also move their t, see Circumference.h). Zero-length segments
// contribute nothing. Sorted by vertex, one entry per vertex.
VertexGradient segmentLengthGradient(const Linearisation& lin, const Vertices& vertices);

// Adds `weight` times the derivative of SurfacePoint p's position, contracted with `g`
// (d/dV of g . p(V) with p's weight fixed), to `out` (unsorted; see compactGradient).
void addSurfacePointGradient(const SurfacePoint& p, const Eigen::Vector3d& g, VertexGradient& out);

// Sorts by vertex and sums entries of the same vertex.
void compactGradient(VertexGradient& gradient);

} // namespace mensura
