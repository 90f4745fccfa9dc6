#include "core/io/MeshBuilder.h"

#include "core/common/InputError.h"
#include "core/mesh/MeshValidation.h"

#include <algorithm>
#include <climits>

namespace mensura {

MeshBuilder::MeshBuilder(std::string source, const MeshReadOptions& options, bool textLocations,
                         int indexBase)
    : source_(std::move(source)), options_(options), textLocations_(textLocations),
      indexBase_(indexBase) {}

void MeshBuilder::checkCounts(std::size_t vertices, std::size_t polygons) const {
  const Limits& limits = options_.limits;
  if (vertices > limits.maxVertices)
    fail("too large: " + std::to_string(vertices) + " vertices, limit " +
         std::to_string(limits.maxVertices));
  if (polygons > limits.maxFaces)
    fail("too large: " + std::to_string(polygons) + " faces, limit " +
         std::to_string(limits.maxFaces));
}

void MeshBuilder::reserve(std::size_t vertices, std::size_t polygons) {
  checkCounts(vertices, polygons);
  if (vertices > static_cast<std::size_t>(vertices_.rows()))
    vertices_.conservativeResize(static_cast<Eigen::Index>(vertices), 3);
  if (polygons > static_cast<std::size_t>(faces_.rows()))
    faces_.conservativeResize(static_cast<Eigen::Index>(polygons), 3);
  sourcePolygon_.reserve(polygons);
  if (textLocations_) polygonPlaces_.reserve(polygons);
}

void MeshBuilder::growVertices() {
  const std::size_t limit = std::min<std::size_t>(options_.limits.maxVertices, INT_MAX);
  if (vertexCount_ >= limit)
    fail("too large: more than " + std::to_string(limit) + " vertices, limit " +
         std::to_string(limit));
  const std::size_t grown = std::min(limit, std::max<std::size_t>(64, 2 * vertexCount_));
  vertices_.conservativeResize(static_cast<Eigen::Index>(grown), 3);
}

void MeshBuilder::growFaces(std::size_t needed) {
  const std::size_t limit = std::min<std::size_t>(options_.limits.maxFaces, INT_MAX);
  if (needed > limit)
    fail("too large: more than " + std::to_string(limit) + " faces, limit " +
         std::to_string(limit));
  const std::size_t grown =
      std::min(limit, std::max<std::size_t>({64, 2 * triangleCount_, needed}));
  faces_.conservativeResize(static_cast<Eigen::Index>(grown), 3);
}

void MeshBuilder::fail(const std::string& reason, std::optional<long> place) const {
  if (textLocations_ && place) throw InputError(source_, reason, *place);
  throw InputError(source_, reason);
}

void MeshBuilder::nonFiniteVertex(long place) const {
  if (textLocations_) fail("vertex has a NaN or infinite coordinate", place);
  fail("vertex " + std::to_string(place) + " has a NaN or infinite coordinate");
}

void MeshBuilder::failAtPolygon(std::size_t polygon, const std::string& what) const {
  if (textLocations_) fail("face " + what, static_cast<long>(polygonPlaces_[polygon]));
  fail("face " + std::to_string(polygon) + " " + what);
}

void MeshBuilder::repeatedCorner(std::size_t polygon, int vertex) const {
  failAtPolygon(polygon, "is degenerate: it uses vertex " + vertexName(vertex) + " more than once");
}

void MeshBuilder::addPolygon(const int* corners, std::size_t count, long place, int group) {
  if (count == 3) {
    addTriangle(corners[0], corners[1], corners[2], place, group);
    return;
  }
  const std::size_t polygon = polygonCount_;
  if (textLocations_) polygonPlaces_.push_back(static_cast<std::uint32_t>(place));
  ++polygonCount_;
  if (count < 3)
    failAtPolygon(polygon, "has " + std::to_string(count) + (count == 1 ? " vertex" : " vertices") +
                               "; a face needs at least three");

  // A repeated corner makes a degenerate polygon (and degenerate or overlapping triangles).
  if (count <= 16) {
    for (std::size_t i = 0; i < count; ++i)
      for (std::size_t j = i + 1; j < count; ++j)
        if (corners[i] == corners[j]) repeatedCorner(polygon, corners[i]);
  } else {
    scratch_.assign(corners, corners + count);
    std::sort(scratch_.begin(), scratch_.end());
    const auto repeated = std::adjacent_find(scratch_.begin(), scratch_.end());
    if (repeated != scratch_.end())
      failAtPolygon(polygon,
                    "is degenerate: it uses vertex " + vertexName(*repeated) + " more than once");
  }

  // Fan from the first corner: fine for convex polygons, and deterministic by topology alone,
  // so every subject of a registered set gets the same triangles.
  if (count > 3) ++polygonsTriangulated_;
  const std::size_t needed = triangleCount_ + count - 2;
  if (needed > static_cast<std::size_t>(faces_.rows())) growFaces(needed);
  for (std::size_t k = 1; k + 1 < count; ++k) {
    int* row = faces_.data() + 3 * triangleCount_++;
    row[0] = corners[0];
    row[1] = corners[k];
    row[2] = corners[k + 1];
    sourcePolygon_.push_back(static_cast<int>(polygon));
    if (group >= 0) triangleGroups_.push_back(group);
  }
}

MeshContents MeshBuilder::finish(VertexColours colours) {
  if (vertexCount_ == 0) fail("no vertices: not a mesh");
  if (triangleCount_ == 0) fail("no faces: a point cloud, not a surface mesh");
  const int n = static_cast<int>(vertexCount_);

  MeshContents contents;
  if (vertices_.rows() != n) vertices_.conservativeResize(n, 3);
  if (faces_.rows() != static_cast<Eigen::Index>(triangleCount_))
    faces_.conservativeResize(static_cast<Eigen::Index>(triangleCount_), 3);
  contents.mesh.vertices = std::move(vertices_);
  contents.mesh.faces = std::move(faces_);

  const auto polygonOf = [&](int triangle) {
    return static_cast<std::size_t>(sourcePolygon_[static_cast<std::size_t>(triangle)]);
  };
  const Faces* known = options_.validatedFaces;
  const bool topology =
      !known || known->rows() != contents.mesh.faces.rows() || *known != contents.mesh.faces;
  const MeshValidation validation =
      validateMesh(contents.mesh.vertices, contents.mesh.faces, 1, topology);
  if (!validation.valid()) {
    const MeshDefect& defect = validation.defects.front();
    if (defect.kind == MeshDefect::Kind::NonFiniteVertex) // caught in addVertex; kept for safety
      fail(defect.describe(n));
    const std::size_t polygon = polygonOf(defect.element);
    switch (defect.kind) {
    case MeshDefect::Kind::IndexOutOfRange:
      failAtPolygon(polygon, "refers to vertex " + vertexName(defect.other) +
                                 ", but there are only " + std::to_string(n) + " vertices");
    case MeshDefect::Kind::DuplicateFace: {
      const std::size_t original = polygonOf(defect.other);
      failAtPolygon(polygon,
                    textLocations_
                        ? "duplicates the face on line " +
                              std::to_string(polygonPlaces_[original]) + " (same three vertices)"
                        : "duplicates face " + std::to_string(original) + " (same three vertices)");
    }
    default:
      failAtPolygon(polygon, defect.describe(n)); // repeats are caught in addPolygon
    }
  }

  MeshReadReport& report = contents.report;
  report.polygonsTriangulated = polygonsTriangulated_;
  report.topologyChecked = topology;
  report.nonManifoldEdges = validation.nonManifoldEdges;
  report.boundaryEdges = validation.boundaryEdges;
  report.inconsistentEdges = validation.inconsistentEdges;
  report.unusedVertices = validation.unusedVertices;
  if (!validation.nonManifoldEdges.empty()) {
    const auto& edge = validation.nonManifoldEdges.front();
    const std::string what = std::to_string(validation.nonManifoldEdges.size()) +
                             " non-manifold edge(s), used by more than two faces; the first " +
                             "joins vertices " + vertexName(edge[0]) + " and " +
                             vertexName(edge[1]);
    if (options_.requireManifold)
      failAtPolygon(polygonOf(validation.nonManifoldEdgeFaces.front()),
                    "makes the mesh non-manifold: " + what);
    report.warnings.push_back(what);
  }
  if (validation.inconsistentEdges > 0)
    report.warnings.push_back(std::to_string(validation.inconsistentEdges) +
                              " edge(s) where neighbouring faces disagree on orientation");
  if (validation.unusedVertices > 0)
    report.warnings.push_back(std::to_string(validation.unusedVertices) +
                              " vertex(es) not used by any face");

  if (colours.rows() != 0 && colours.rows() != n)
    fail("colours given for " + std::to_string(colours.rows()) + " of " + std::to_string(n) +
         " vertices");
  contents.colours = std::move(colours);
  contents.sourcePolygon = std::move(sourcePolygon_);
  contents.triangleGroups = std::move(triangleGroups_);
  return contents;
}

} // namespace mensura
