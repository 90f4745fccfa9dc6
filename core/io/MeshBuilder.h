#pragma once
// The back half of every mesh reader: collects the vertices and polygons a parser reads,
// fan-triangulates, applies the size limits, validates (MeshValidation) and turns each problem
// into an InputError that names the file and the place (line, or element index for binary data).

#include "core/io/MeshContents.h"

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mensura {

class MeshBuilder {
public:
  // source:        in, the file name for messages
  // options:       in, limits and the manifold requirement
  // textLocations: in, places passed below are line numbers (true) or element indices (false)
  // indexBase:     in, added to vertex indices in messages so they read as written (1 for OBJ)
  MeshBuilder(std::string source, const MeshReadOptions& options, bool textLocations,
              int indexBase = 0);

  // Announced counts, checked against the limits ("too large: ...") without allocating.
  void checkCounts(std::size_t vertices, std::size_t polygons) const;
  // Reserves for the announced counts (call once they are known to be plausible).
  void reserve(std::size_t vertices, std::size_t polygons);

  // place: in, line or element index, for messages
  void addVertex(double x, double y, double z, long place) {
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) nonFiniteVertex(place);
    if (vertexCount_ == static_cast<std::size_t>(vertices_.rows())) growVertices();
    double* row = vertices_.data() + 3 * vertexCount_++;
    row[0] = x;
    row[1] = y;
    row[2] = z;
  }

  // corners: in, `count` 0-based vertex indices (range is checked in finish(), so files may refer
  //          to vertices that come later); group: in, OBJ group index, or -1
  void addPolygon(const int* corners, std::size_t count, long place, int group = -1);

  // The common case, inline: one triangle.
  void addTriangle(int a, int b, int c, long place, int group = -1) {
    const std::size_t polygon = polygonCount_++;
    if (textLocations_) polygonPlaces_.push_back(static_cast<std::uint32_t>(place));
    if (a == b || a == c || b == c) repeatedCorner(polygon, a == b || a == c ? a : b);
    if (triangleCount_ == static_cast<std::size_t>(faces_.rows())) growFaces(triangleCount_ + 1);
    int* row = faces_.data() + 3 * triangleCount_++;
    row[0] = a;
    row[1] = b;
    row[2] = c;
    sourcePolygon_.push_back(static_cast<int>(polygon));
    if (group >= 0) triangleGroups_.push_back(group);
  }

  std::size_t vertexCount() const { return vertexCount_; }
  const MeshReadOptions& options() const { return options_; }
  const std::string& source() const { return source_; }

  // Throws InputError(source, reason, line) where line is set only for text places.
  [[noreturn]] void fail(const std::string& reason, std::optional<long> place = {}) const;

  // Validates and hands over the mesh. colours: in, empty or one row per vertex.
  MeshContents finish(VertexColours colours = {});

private:
  [[noreturn]] void nonFiniteVertex(long place) const;
  void growVertices();
  [[noreturn]] void repeatedCorner(std::size_t polygon, int vertex) const;
  void growFaces(std::size_t needed);
  [[noreturn]] void failAtPolygon(std::size_t polygon, const std::string& what) const;
  std::string vertexName(long index) const { return std::to_string(index + indexBase_); }

  std::string source_;
  MeshReadOptions options_;
  bool textLocations_;
  int indexBase_;
  std::size_t vertexCount_ = 0;
  std::size_t polygonCount_ = 0;
  int polygonsTriangulated_ = 0;
  // Filled in place (rows beyond the counts are spare capacity), so nothing is copied at the end
  // when the announced counts were right.
  Vertices vertices_;
  Faces faces_;
  std::size_t triangleCount_ = 0;
  std::vector<int> sourcePolygon_;           // per triangle
  std::vector<int> triangleGroups_;          // per triangle when groups are given
  std::vector<std::uint32_t> polygonPlaces_; // per polygon, text formats only (line numbers)
  std::vector<int> scratch_;
};

} // namespace mensura
