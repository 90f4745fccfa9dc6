#pragma once
// The volume a closed triangle mesh encloses, by the divergence theorem: the sum over faces of
// the signed tetrahedra they span with a reference point, V = sum (a - o) . ((b - o) x (c - o)) / 6.
// Exact for any closed, consistently oriented mesh (outward faces give a positive volume) and
// independent of o there; o is the vertices' centroid, so that a small hole (an open mouth or
// eye) costs only the volume of its cone to the centre rather than one to a distant origin.
// Units: mm^3 for vertices in mm.

#include "core/mesh/TriangleMesh.h"

namespace mensura {

// faces: in, oriented triangles; vertices: in.
double enclosedVolume(const Faces& faces, const Vertices& vertices);

// d enclosedVolume / d V, one row per vertex (dense: every vertex of a face moves the volume).
// For a closed mesh it is the sum over the faces around each vertex of (b x c) / 6 with b, c the
// face's other two corners in order, which the reference point drops out of.
// gradient: out, resized to vertices.rows() x 3. Returns the volume too, from the same pass.
double enclosedVolumeGradient(const Faces& faces, const Vertices& vertices, Vertices& gradient);

} // namespace mensura
