#pragma once
// A triangle mesh as two dense Eigen matrices. Row-major, so that the vertex block flattens to
// [x0 y0 z0 x1 y1 z1 ...]: the layout of a shape vector in the PCA space.

#include <Eigen/Core>

namespace mensura {

using Vertices = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using Faces = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct TriangleMesh {
  Vertices vertices; // one row per vertex, in mm
  Faces faces;       // one row per triangle, 0-based vertex indices, counter-clockwise outward

  int vertexCount() const { return static_cast<int>(vertices.rows()); }
  int faceCount() const { return static_cast<int>(faces.rows()); }
};

// The vertex block as one flat shape vector (a view, no copy).
inline Eigen::Map<const Eigen::VectorXd> asShapeVector(const Vertices& v) {
  return {v.data(), v.size()};
}
inline Eigen::Map<Eigen::VectorXd> asShapeVector(Vertices& v) { return {v.data(), v.size()}; }

} // namespace mensura
