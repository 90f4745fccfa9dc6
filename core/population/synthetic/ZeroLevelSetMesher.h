#pragma once
// Meshes the zero level set of a signed-distance function with marching tetrahedra on a
// uniform grid (each cube split into six tetrahedra along its main diagonal, the same way in
// every cube), which always gives a closed, consistently oriented 2-manifold. Only blocks of
// the grid near the surface are evaluated.

#include "core/mesh/TriangleMesh.h"
#include "core/population/synthetic/SdfPrimitives.h"

#include <functional>

namespace mensura::synth {

// sdf:     in, negative inside; assumed at most `lipschitz` times steeper than a distance
// box:     in, the region to mesh (the surface must lie strictly inside it)
// spacing: in, grid spacing in mm
// Returns the largest connected component, outward-oriented (counter-clockwise seen from
// outside).
TriangleMesh meshZeroLevelSet(const std::function<double(const Vec3&)>& sdf, const Box& box,
                              double spacing, double lipschitz = 1.5);

} // namespace mensura::synth
