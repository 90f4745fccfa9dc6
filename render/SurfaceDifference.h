#pragma once
// Per-vertex differences between two shapes of one topology, for the colour maps: how far, along
// the reference surface's normal, each vertex of a shape lies outside (+) or inside (-) the
// reference. With vertex correspondence this is the signed distance the designer reads ("the
// waist grew 12 mm here"); it is exact where the displacement is normal to the surface.

#include "core/mesh/TriangleMesh.h"

#include <Eigen/Core>

namespace mensura::render {

// Unit area-weighted vertex normals (outward for counter-clockwise faces); zero for a vertex
// with no face of non-zero area.
Vertices vertexNormals(const Vertices& vertices, const Faces& faces);

// (shape[i] - reference[i]) . n_reference[i] for every vertex i, in the units of the vertices.
// Throws std::invalid_argument when the vertex counts differ (the user's reference is of
// another topology) or a face index is out of range.
Eigen::VectorXd signedDistance(const Vertices& shape, const Vertices& reference,
                               const Faces& faces);

} // namespace mensura::render
