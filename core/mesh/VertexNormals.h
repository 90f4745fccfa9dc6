#pragma once
// Per-vertex normals for export (OBJ `vn`, PLY nx ny nz, glTF NORMAL): the sum of the normals of
// the triangles around each vertex, weighted by their areas (the unnormalised cross product
// carries twice the area), then made unit. Smooth shading in other tools then looks like
// Mensura's own viewport.

#include "core/mesh/TriangleMesh.h"

namespace mensura {

// mesh: in, valid indices, counter-clockwise outward faces
// Returns one unit row per vertex; a vertex no triangle (or only degenerate ones) touches gets
// (0, 0, 0), which every reader accepts and no renderer mistakes for a direction.
Vertices vertexNormals(const TriangleMesh& mesh);

// One unit normal per triangle (corner order a, b, c: (b - a) x (c - a)); zero if degenerate.
Vertices faceNormals(const TriangleMesh& mesh);

} // namespace mensura
