#pragma once
// The back half of every mesh reader: collects the vertices and polygons a parser reads,
// fan-triangulates, applies the size limits, validates (MeshValidation) and turns each problem
// into an InputError that names the file and the place (line, or element index for binary data).

#include "core/io/MeshContents.h"

#include <cmath>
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
    if (vertexCount_ >= options_.limits.maxVertices) tooManyVertices();
    coordinates_.insert(coordinates_.end(), {x, y, z});
    ++vertexCount_;
  }

  // corners: in, `count` 0-based vertex indices (range is checked in finish(), so files may refer
  //          to vertices that come later); group: in, OBJ group index, or -1
  void addPolygon(const int* corners, std::size_t count, long place, int group = -1);

  std::size_t vertexCount() const { return vertexCount_; }
  std::size_t polygonCount() const { return polygonCount_; }
  const MeshReadOptions& options() const { return options_; }
  const std::string& source() const { return source_; }

  // Throws InputError(source, reason, line) where line is set only for text places.
  [[noreturn]] void fail(const std::string& reason, std::optional<long> place = {}) const;

  // Validates and hands over the mesh. colors: in, empty or one row per vertex.
  MeshContents finish(VertexColors colors = {});

private:
  [[noreturn]] void nonFiniteVertex(long place) const;
  [[noreturn]] void tooManyVertices() const;
  [[noreturn]] void failAtPolygon(std::size_t polygon, const std::string& what) const;
  std::string vertexName(long index) const { return std::to_string(index + indexBase_); }

  std::string source_;
  MeshReadOptions options_;
  bool textLocations_;
  int indexBase_;
  std::size_t vertexCount_ = 0;
  std::size_t polygonCount_ = 0;
  int polygonsTriangulated_ = 0;
  std::vector<double> coordinates_;
  std::vector<int> triangles_;      // 3 per triangle
  std::vector<int> sourcePolygon_;  // per triangle
  std::vector<int> triangleGroups_; // per triangle when groups are given
  std::vector<long> polygonPlaces_; // per polygon, text formats only
  std::vector<int> scratch_;
};

} // namespace mensura
