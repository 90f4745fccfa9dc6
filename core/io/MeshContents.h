#pragma once
// What the mesh readers take and give: options and limits in; the triangle mesh out, with what a
// file may carry beyond it (per-vertex colours, OBJ face groups, the polygon each triangle came
// from) and a report of what was repaired or is suspicious.

#include "core/common/Limits.h"
#include "core/mesh/TriangleMesh.h"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mensura {

// 8-bit RGB per vertex, one row per vertex.
using VertexColours = Eigen::Matrix<std::uint8_t, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct MeshReadOptions {
  Limits limits = defaultLimits; // counts and bytes past which a file is refused before allocating
  bool requireManifold = false;  // non-manifold edges are an error instead of a report entry
  // Faces already validated, e.g. a training set's template when reading its subjects: a file
  // with exactly these triangles skips the duplicate and edge analysis (coordinates and index
  // range are still checked). The report then has topologyChecked == false.
  const Faces* validatedFaces = nullptr;
};

struct MeshReadReport {
  int polygonsTriangulated = 0;                     // faces with more than 3 corners (fan split)
  std::vector<std::array<int, 2>> nonManifoldEdges; // (a < b) edges used by more than two faces
  long boundaryEdges = 0;                           // edges used by one face (0: closed surface)
  long inconsistentEdges = 0;                       // edges whose two faces disagree on orientation
  int unusedVertices = 0;                           // vertices no face refers to
  bool topologyChecked = true; // false: faces equal MeshReadOptions::validatedFaces, not analysed
  std::vector<std::string> warnings; // one line each, for the CLI and the GUI
};

struct MeshContents {
  TriangleMesh mesh;
  VertexColours colours;            // empty, or one row per vertex
  std::vector<int> sourcePolygon; // per triangle: the 0-based face of the file it was split from
  // OBJ only (empty for other formats): per triangle an index into groupNames, the `g` statement
  // it was read under. Faces before any `g` belong to "default", as the OBJ specification says.
  std::vector<int> triangleGroups;
  std::vector<std::string> groupNames; // in order of first appearance, each name once
  MeshReadReport report;
};

struct MeshWriteOptions {
  bool binary = true;                   // PLY only: binary (default) or ASCII; OBJ is text
  bool bigEndian = false;               // binary PLY only
  bool singlePrecision = false;         // PLY only: float instead of double coordinates
  const VertexColours* colours = nullptr; // optional, one row per vertex
  // Optional, one unit row per vertex: OBJ `vn` lines (faces then read `f a//a b//b c//c`),
  // PLY nx, ny, nz properties of the coordinates' type. STL stores facet normals of its own.
  const Vertices* normals = nullptr;
  // The length unit ("mm", "cm", "m", "in") and the up axis ("+y", "-z", ...) of the
  // coordinates, for people and tools: OBJ `# units: mm` and PLY `comment units mm` lines, a
  // binary STL's header text, glTF's asset extras. Empty: not written.
  std::string unit;
  std::string up;
};

// The comment lines that say `options.unit` and `options.up` ("units: mm", "up: +z").
std::vector<std::string> unitComments(const MeshWriteOptions& options);

// The triangles read under OBJ group `group`, with only the vertices they use, kept in their
// original order (so a contiguous block such as MakeHuman's `body` keeps its numbering).
// contents:     in, an OBJ read result
// group:        in, the group name; throws std::invalid_argument if the file has no such group
// vertexMap:    out, optional: per vertex of the result, its index in contents.mesh
// triangleMap:  out, optional: per triangle of the result, its index in contents.mesh
TriangleMesh extractGroup(const MeshContents& contents, std::string_view group,
                          std::vector<int>* vertexMap = nullptr,
                          std::vector<int>* triangleMap = nullptr);

} // namespace mensura
