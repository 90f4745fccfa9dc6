#include "core/mesh/MeshValidation.h"

#include "core/common/InputError.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>

namespace mensura {
namespace {

// One side of a face, filed under its smaller vertex: the larger vertex, the face's third vertex
// and the face (with the direction the face traverses the edge in the lowest bit).
struct EdgeUse {
  int hi;
  int third;
  std::uint32_t faceAndDirection;
  int face() const { return static_cast<int>(faceAndDirection >> 1); }
  bool forward() const { return faceAndDirection & 1u; }
};

} // namespace

std::string MeshDefect::describe(int vertexCount) const {
  const std::string face = "face " + std::to_string(element);
  switch (kind) {
  case Kind::NonFiniteVertex:
    return "vertex " + std::to_string(element) + " has a NaN or infinite coordinate";
  case Kind::IndexOutOfRange:
    return face + " refers to vertex " + std::to_string(other) + ", but there are " +
           std::to_string(vertexCount) + " vertices";
  case Kind::RepeatedVertex:
    return face + " is degenerate: it uses vertex " + std::to_string(other) + " more than once";
  case Kind::DuplicateFace:
    return face + " duplicates face " + std::to_string(other) + " (same three vertices)";
  }
  return face + " is invalid";
}

MeshValidation validateMesh(const Vertices& vertices, const Faces& faces, int maxDefects) {
  MeshValidation result;
  std::vector<MeshDefect>& defects = result.defects;
  const auto add = [&](MeshDefect::Kind kind, int element, int other) {
    if (static_cast<int>(defects.size()) < maxDefects)
      defects.push_back({kind, element, other});
    else
      result.defectsTruncated = true;
  };
  const int n = static_cast<int>(vertices.rows());
  const int faceCount = static_cast<int>(faces.rows());

  for (int v = 0; v < n; ++v)
    if (!vertices.row(v).allFinite()) add(MeshDefect::Kind::NonFiniteVertex, v, 0);

  std::vector<int> start(static_cast<std::size_t>(n) + 2, 0);
  bool indexDefects = false;
  for (int f = 0; f < faceCount; ++f) {
    const int a = faces(f, 0), b = faces(f, 1), c = faces(f, 2);
    bool inRange = true;
    for (const int index : {a, b, c})
      if (index < 0 || index >= n) {
        add(MeshDefect::Kind::IndexOutOfRange, f, index);
        inRange = false;
        break;
      }
    if (!inRange) {
      indexDefects = true;
    } else if (a == b || a == c || b == c) {
      add(MeshDefect::Kind::RepeatedVertex, f, a == b || a == c ? a : b);
      indexDefects = true;
    } else {
      for (const int lo : {std::min(a, b), std::min(b, c), std::min(c, a)})
        ++start[static_cast<std::size_t>(lo) + 2];
    }
  }

  // Counting sort of the edge uses by their smaller vertex (start[v + 1] is v's first slot).
  for (std::size_t v = 2; v < start.size(); ++v)
    start[v] += start[v - 1];
  std::vector<EdgeUse> uses(static_cast<std::size_t>(start.back()));
  for (int f = 0; f < faceCount; ++f) {
    const int corner[3] = {faces(f, 0), faces(f, 1), faces(f, 2)};
    if (std::any_of(corner, corner + 3, [n](int i) { return i < 0 || i >= n; }) ||
        corner[0] == corner[1] || corner[0] == corner[2] || corner[1] == corner[2])
      continue;
    for (int k = 0; k < 3; ++k) {
      const int a = corner[k], b = corner[(k + 1) % 3], third = corner[(k + 2) % 3];
      const auto slot =
          static_cast<std::size_t>(start[static_cast<std::size_t>(std::min(a, b)) + 1]++);
      uses[slot] = {std::max(a, b), third, static_cast<std::uint32_t>(f) * 2u + (a < b ? 1u : 0u)};
    }
  }

  // Within a vertex's bucket, sorted by (other end, third vertex, face), a run of equal `hi` is
  // the faces around one edge, and equal `third` within it are faces with the same three
  // vertices. Each face is checked for duplicates on one edge only: the one without its largest
  // vertex (third > hi).
  std::vector<MeshDefect> duplicates; // found out of face order; merged with the list below
  for (int v = 0; v < n; ++v) {
    const auto first = uses.begin() + start[static_cast<std::size_t>(v)];
    const auto last = uses.begin() + start[static_cast<std::size_t>(v) + 1];
    std::sort(first, last, [](const EdgeUse& x, const EdgeUse& y) {
      return std::tie(x.hi, x.third, x.faceAndDirection) <
             std::tie(y.hi, y.third, y.faceAndDirection);
    });
    for (auto run = first; run < last;) {
      auto end = run + 1;
      while (end < last && end->hi == run->hi)
        ++end;
      const auto count = end - run;
      if (count == 1) ++result.boundaryEdges;
      if (count == 2 && run->forward() == (run + 1)->forward()) ++result.inconsistentEdges;
      if (count > 2) {
        result.nonManifoldEdges.push_back({v, run->hi});
        result.nonManifoldEdgeFaces.push_back((run + 2)->face());
      }
      for (auto it = run + 1; it < end; ++it)
        if (it->third > it->hi && it->third == (it - 1)->third) {
          auto original = it - 1;
          while (original > run && (original - 1)->third == it->third)
            --original;
          duplicates.push_back({MeshDefect::Kind::DuplicateFace, it->face(), original->face()});
        }
      run = end;
    }
  }

  // Earliest problem first: vertices, then faces by index.
  defects.insert(defects.end(), duplicates.begin(), duplicates.end());
  std::stable_sort(defects.begin(), defects.end(), [](const MeshDefect& x, const MeshDefect& y) {
    const bool xVertex = x.kind == MeshDefect::Kind::NonFiniteVertex;
    const bool yVertex = y.kind == MeshDefect::Kind::NonFiniteVertex;
    if (xVertex != yVertex) return xVertex;
    return x.element < y.element;
  });
  if (static_cast<int>(defects.size()) > maxDefects) {
    defects.resize(static_cast<std::size_t>(std::max(maxDefects, 0)));
    result.defectsTruncated = true;
  }
  if (indexDefects) { // the edge structure of a partly broken list means little
    result.nonManifoldEdges.clear();
    result.nonManifoldEdgeFaces.clear();
    result.boundaryEdges = result.inconsistentEdges = 0;
  }
  return result;
}

MeshValidation requireValidMesh(const TriangleMesh& mesh, const std::string& source,
                                bool requireManifold) {
  MeshValidation result = validateMesh(mesh.vertices, mesh.faces, 1);
  if (!result.valid())
    throw InputError(source, result.defects.front().describe(mesh.vertexCount()));
  if (requireManifold && !result.nonManifoldEdges.empty()) {
    const auto& edge = result.nonManifoldEdges.front();
    throw InputError(source,
                     "non-manifold edge between vertices " + std::to_string(edge[0]) + " and " +
                         std::to_string(edge[1]) + " (used by more than two faces, e.g. face " +
                         std::to_string(result.nonManifoldEdgeFaces.front()) + "); " +
                         std::to_string(result.nonManifoldEdges.size()) + " such edges in all");
  }
  return result;
}

} // namespace mensura
