#pragma once
// Isotropic remeshing of a closed triangle mesh onto an implicit surface (Botsch & Kobbelt
// 2004): split long edges, collapse short ones, flip towards valence 6, relax tangentially,
// project onto the zero level set. Turns the marching-tetrahedra soup into well-shaped
// triangles at a chosen budget, keeping the mesh closed, manifold and of the same genus.

#include "core/mesh/TriangleMesh.h"
#include "core/population/synthetic/SdfPrimitives.h"

#include <functional>

namespace mensura::synth {

struct RemeshOptions {
  int targetFaces = 40000; // the budget; met exactly (rounded up to even) when exactFaceCount
  bool exactFaceCount = true;
  int iterations = 5;
  // Local edge length relative to the average (> 0), e.g. smaller on hands and face.
  std::function<double(const Vec3&)> relativeEdgeLength;
};

// input: in, closed, manifold, outward-oriented
// sdf:   in, the surface to stay on (negative inside)
TriangleMesh remeshOntoSurface(const TriangleMesh& input,
                               const std::function<double(const Vec3&)>& sdf,
                               const RemeshOptions& options);

} // namespace mensura::synth
