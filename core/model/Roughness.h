#pragma once
// How rough a mesh is: its Laplacian energy sum_i |p_i - mean of p_i's one-ring|^2 (uniform
// "umbrella" Laplacian, mm^2). The model keeps the largest value over its training meshes, so
// the evaluation can tell a predicted body with more local bumps than any real one.

#include "core/mesh/MeshTopology.h"
#include "core/mesh/TriangleMesh.h"

namespace mensura {

// topology: in, of the mesh; vertices: in, one row per topology vertex.
// Isolated vertices (no neighbours) contribute nothing.
double laplacianEnergy(const MeshTopology& topology, const Vertices& vertices);

// Per vertex |p_i - mean of p_i's one-ring| (mm): how sharply the surface bends there. A fin or a
// spike stands out as a vertex bent far more than any training body is at that vertex.
Eigen::VectorXd umbrellaMagnitudes(const MeshTopology& topology, const Vertices& vertices);

} // namespace mensura
