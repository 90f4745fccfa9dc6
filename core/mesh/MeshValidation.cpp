#include "core/mesh/MeshValidation.h"

#include "core/common/InputError.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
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

// Order by (hi, third, face); hi and third are valid indices, so never negative.
std::uint64_t sortKey(const EdgeUse& use) {
  return std::uint64_t{static_cast<std::uint32_t>(use.hi)} << 32 |
         static_cast<std::uint32_t>(use.third);
}
bool operator<(const EdgeUse& x, const EdgeUse& y) {
  const std::uint64_t kx = sortKey(x), ky = sortKey(y);
  return kx < ky || (kx == ky && x.faceAndDirection < y.faceAndDirection);
}

// Buckets hold about six uses each: insertion sort, with std::sort for the rare large fan.
template <class It> void sortBucket(It first, It last) {
  if (last - first > 32) {
    std::sort(first, last);
    return;
  }
  for (It i = first + 1; i < last; ++i) {
    const EdgeUse use = *i;
    It j = i;
    for (; j > first && use < *(j - 1); --j)
      *j = *(j - 1);
    *j = use;
  }
}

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

MeshValidation validateMesh(const Vertices& vertices, const Faces& faces, int maxDefects,
                            bool topology) {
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

  // Raw access: this runs for every mesh read, and Eigen's checked indexing costs here.
  const double* xyz = vertices.data();
  for (int v = 0; v < n; ++v) {
    const double* p = xyz + 3 * static_cast<std::size_t>(v);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      add(MeshDefect::Kind::NonFiniteVertex, v, 0);
  }
  const int* corners = faces.data();
  const auto cornerOf = [corners](int f, int k) {
    return corners[3 * static_cast<std::size_t>(f) + static_cast<std::size_t>(k)];
  };

  std::vector<int> start(static_cast<std::size_t>(n) + 2, 0);
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  bool indexDefects = false;
  for (int f = 0; f < faceCount; ++f) {
    const int a = cornerOf(f, 0), b = cornerOf(f, 1), c = cornerOf(f, 2);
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
      used[static_cast<std::size_t>(a)] = used[static_cast<std::size_t>(b)] =
          used[static_cast<std::size_t>(c)] = 1;
    }
  }

  result.unusedVertices = static_cast<int>(std::count(used.begin(), used.end(), 0));
  if (!topology) return result; // in face order already: no duplicates to merge

  // Counting sort of the edge uses by their smaller vertex (start[v + 1] is v's first slot).
  for (std::size_t v = 2; v < start.size(); ++v)
    start[v] += start[v - 1];
  // Every slot is written below, so the array is not zeroed first.
  const auto uses =
      std::make_unique_for_overwrite<EdgeUse[]>(static_cast<std::size_t>(start.back()));
  for (int f = 0; f < faceCount; ++f) {
    const int corner[3] = {cornerOf(f, 0), cornerOf(f, 1), cornerOf(f, 2)};
    if (std::any_of(corner, corner + 3, [n](int i) { return i < 0 || i >= n; }) ||
        corner[0] == corner[1] || corner[0] == corner[2] || corner[1] == corner[2])
      continue;
    const auto file = [&](int a, int b, int third) {
      const auto slot =
          static_cast<std::size_t>(start[static_cast<std::size_t>(std::min(a, b)) + 1]++);
      uses[slot] = {std::max(a, b), third, static_cast<std::uint32_t>(f) * 2u + (a < b ? 1u : 0u)};
    };
    file(corner[0], corner[1], corner[2]);
    file(corner[1], corner[2], corner[0]);
    file(corner[2], corner[0], corner[1]);
  }

  // Within a vertex's bucket, sorted by (other end, third vertex, face), a run of equal `hi` is
  // the faces around one edge, and equal `third` within it are faces with the same three
  // vertices. Each face is checked for duplicates on one edge only: the one without its largest
  // vertex (third > hi).
  std::vector<MeshDefect> duplicates; // found out of face order; merged with the list below
  for (int v = 0; v < n; ++v) {
    EdgeUse* const first = uses.get() + start[static_cast<std::size_t>(v)];
    EdgeUse* const last = uses.get() + start[static_cast<std::size_t>(v) + 1];
    sortBucket(first, last);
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
