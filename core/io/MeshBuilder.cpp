#include "core/io/MeshBuilder.h"

#include "core/common/InputError.h"
#include "core/mesh/MeshValidation.h"

#include <algorithm>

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
  coordinates_.reserve(3 * vertices);
  triangles_.reserve(3 * polygons);
  sourcePolygon_.reserve(polygons);
  if (textLocations_) polygonPlaces_.reserve(polygons);
}

void MeshBuilder::fail(const std::string& reason, std::optional<long> place) const {
  if (textLocations_ && place) throw InputError(source_, reason, *place);
  throw InputError(source_, reason);
}

void MeshBuilder::nonFiniteVertex(long place) const {
  if (textLocations_) fail("vertex has a NaN or infinite coordinate", place);
  fail("vertex " + std::to_string(place) + " has a NaN or infinite coordinate");
}

void MeshBuilder::tooManyVertices() const {
  fail("too large: more than " + std::to_string(options_.limits.maxVertices) + " vertices, limit " +
       std::to_string(options_.limits.maxVertices));
}

void MeshBuilder::failAtPolygon(std::size_t polygon, const std::string& what) const {
  if (textLocations_) fail("face " + what, polygonPlaces_[polygon]);
  fail("face " + std::to_string(polygon) + " " + what);
}

void MeshBuilder::addPolygon(const int* corners, std::size_t count, long place, int group) {
  const std::size_t polygon = polygonCount_;
  if (textLocations_) polygonPlaces_.push_back(place);
  ++polygonCount_;
  if (count < 3)
    failAtPolygon(polygon, "has " + std::to_string(count) + (count == 1 ? " vertex" : " vertices") +
                               "; a face needs at least three");
  if (triangles_.size() / 3 + (count - 2) > options_.limits.maxFaces)
    fail("too large: more than " + std::to_string(options_.limits.maxFaces) + " faces, limit " +
         std::to_string(options_.limits.maxFaces));

  // A repeated corner makes a degenerate polygon (and degenerate or overlapping triangles).
  if (count <= 16) {
    for (std::size_t i = 0; i < count; ++i)
      for (std::size_t j = i + 1; j < count; ++j)
        if (corners[i] == corners[j])
          failAtPolygon(polygon, "is degenerate: it uses vertex " + vertexName(corners[i]) +
                                     " more than once");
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
  for (std::size_t k = 1; k + 1 < count; ++k) {
    triangles_.insert(triangles_.end(), {corners[0], corners[k], corners[k + 1]});
    sourcePolygon_.push_back(static_cast<int>(polygon));
    if (group >= 0) triangleGroups_.push_back(group);
  }
}

MeshContents MeshBuilder::finish(VertexColors colors) {
  if (vertexCount_ == 0) fail("no vertices: not a mesh");
  if (triangles_.empty()) fail("no faces: a point cloud, not a surface mesh");
  const int n = static_cast<int>(vertexCount_);
  const std::size_t triangleCount = triangles_.size() / 3;

  // Range first, so the message can quote the index as written in the file.
  for (std::size_t t = 0; t < triangleCount; ++t)
    for (int k = 0; k < 3; ++k) {
      const int index = triangles_[3 * t + static_cast<std::size_t>(k)];
      if (index < 0 || index >= n)
        failAtPolygon(static_cast<std::size_t>(sourcePolygon_[t]),
                      "refers to vertex " + vertexName(index) + ", but there are only " +
                          std::to_string(n) + " vertices");
    }

  MeshContents contents;
  contents.mesh.vertices = Eigen::Map<const Vertices>(coordinates_.data(), n, 3);
  contents.mesh.faces =
      Eigen::Map<const Faces>(triangles_.data(), static_cast<Eigen::Index>(triangleCount), 3);
  std::vector<double>().swap(coordinates_);
  std::vector<int>().swap(triangles_);

  const MeshValidation validation = validateMesh(contents.mesh.vertices, contents.mesh.faces, 1);
  if (!validation.valid()) {
    const MeshDefect& defect = validation.defects.front();
    const std::size_t polygon =
        static_cast<std::size_t>(sourcePolygon_[static_cast<std::size_t>(defect.element)]);
    if (defect.kind == MeshDefect::Kind::DuplicateFace) {
      const std::size_t original =
          static_cast<std::size_t>(sourcePolygon_[static_cast<std::size_t>(defect.other)]);
      failAtPolygon(polygon,
                    textLocations_
                        ? "duplicates the face on line " +
                              std::to_string(polygonPlaces_[original]) + " (same three vertices)"
                        : "duplicates face " + std::to_string(original) + " (same three vertices)");
    }
    failAtPolygon(polygon, defect.describe(n)); // not reached: checked while adding
  }

  MeshReadReport& report = contents.report;
  report.polygonsTriangulated = polygonsTriangulated_;
  report.nonManifoldEdges = validation.nonManifoldEdges;
  report.boundaryEdges = validation.boundaryEdges;
  report.inconsistentEdges = validation.inconsistentEdges;
  if (!validation.nonManifoldEdges.empty()) {
    const auto& edge = validation.nonManifoldEdges.front();
    const std::string what = std::to_string(validation.nonManifoldEdges.size()) +
                             " non-manifold edge(s), used by more than two faces; the first " +
                             "joins vertices " + vertexName(edge[0]) + " and " +
                             vertexName(edge[1]);
    if (options_.requireManifold) {
      const int face = validation.nonManifoldEdgeFaces.front();
      failAtPolygon(static_cast<std::size_t>(sourcePolygon_[static_cast<std::size_t>(face)]),
                    "makes the mesh non-manifold: " + what);
    }
    report.warnings.push_back(what);
  }
  if (validation.inconsistentEdges > 0)
    report.warnings.push_back(std::to_string(validation.inconsistentEdges) +
                              " edge(s) where neighbouring faces disagree on orientation");

  std::vector<bool> used(vertexCount_, false);
  for (Eigen::Index t = 0; t < contents.mesh.faces.rows(); ++t)
    for (int k = 0; k < 3; ++k)
      used[static_cast<std::size_t>(contents.mesh.faces(t, k))] = true;
  report.unusedVertices = static_cast<int>(std::count(used.begin(), used.end(), false));
  if (report.unusedVertices > 0)
    report.warnings.push_back(std::to_string(report.unusedVertices) +
                              " vertex(es) not used by any face");

  if (colors.rows() != 0 && colors.rows() != n)
    fail("colours given for " + std::to_string(colors.rows()) + " of " + std::to_string(n) +
         " vertices");
  contents.colors = std::move(colors);
  contents.sourcePolygon = std::move(sourcePolygon_);
  contents.triangleGroups = std::move(triangleGroups_);
  return contents;
}

} // namespace mensura
