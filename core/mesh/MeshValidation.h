#pragma once
// Checks a triangle list before anything computes on it: finite coordinates, indices in range,
// no triangle that repeats a vertex, no triangle given twice, and the edge structure (boundary,
// non-manifold and inconsistently oriented edges). Linear time: edges and faces are bucketed by
// their smallest vertex instead of being sorted or hashed.

#include "core/mesh/TriangleMesh.h"

#include <array>
#include <string>
#include <vector>

namespace mensura {

// One defect that makes a triangle list unusable.
struct MeshDefect {
  enum class Kind {
    NonFiniteVertex, // element = vertex with a NaN or infinite coordinate
    IndexOutOfRange, // element = face, other = the offending index
    RepeatedVertex,  // element = face, other = the vertex it uses twice
    DuplicateFace,   // element = face, other = the earlier face with the same three vertices
  };
  Kind kind;
  int element = 0;
  int other = 0;

  // In words, e.g. "face 12 refers to vertex 99, but there are 40 vertices".
  std::string describe(int vertexCount) const;
};

struct MeshValidation {
  std::vector<MeshDefect> defects; // vertices first, then faces in order; capped (see below)
  bool defectsTruncated = false;   // more defects existed than were recorded

  // Edge structure; only computed when every face has three distinct, in-range indices.
  std::vector<std::array<int, 2>> nonManifoldEdges; // (a < b), used by more than two faces
  std::vector<int> nonManifoldEdgeFaces;            // per non-manifold edge: its third face
  long boundaryEdges = 0;                           // edges used by exactly one face
  long inconsistentEdges = 0; // edges whose two faces traverse them in the same direction
  int unusedVertices = 0;     // vertices no (valid) face refers to

  bool valid() const { return defects.empty(); }
  bool manifold() const { return valid() && nonManifoldEdges.empty(); }
  bool closed() const { return manifold() && boundaryEdges == 0; }
  bool consistentlyOriented() const { return inconsistentEdges == 0; }
};

// Analyses a triangle list.
// vertices:   in, one row per vertex
// faces:      in, one row per triangle, 0-based
// maxDefects: in, stop recording defects after this many (counting continues only as a flag)
// topology:   in, false: check only coordinates, index range and repeated corners (cheap), not
//             duplicates and edges; for faces already validated, e.g. a training set's template
MeshValidation validateMesh(const Vertices& vertices, const Faces& faces, int maxDefects = 100,
                            bool topology = true);

// Throws InputError(source, ...) for the first defect, and for the first non-manifold edge when
// requireManifold is set. Returns the analysis otherwise (so callers can report warnings).
// source: in, the name the user knows the mesh by (a file path)
MeshValidation requireValidMesh(const TriangleMesh& mesh, const std::string& source,
                                bool requireManifold = false);

} // namespace mensura
