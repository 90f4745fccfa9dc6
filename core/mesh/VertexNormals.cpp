#include "core/mesh/VertexNormals.h"

#include <Eigen/Geometry>

namespace mensura {
namespace {

Eigen::Vector3d areaNormal(const TriangleMesh& mesh, Eigen::Index t) {
  const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(t, 0));
  const Eigen::Vector3d b = mesh.vertices.row(mesh.faces(t, 1));
  const Eigen::Vector3d c = mesh.vertices.row(mesh.faces(t, 2));
  return (b - a).cross(c - a);
}

void normaliseRows(Vertices& rows) {
  for (Eigen::Index i = 0; i < rows.rows(); ++i) {
    const double length = rows.row(i).norm();
    if (length > 0.0) rows.row(i) /= length;
    else rows.row(i).setZero();
  }
}

} // namespace

Vertices vertexNormals(const TriangleMesh& mesh) {
  Vertices normals = Vertices::Zero(mesh.vertices.rows(), 3);
  for (Eigen::Index t = 0; t < mesh.faces.rows(); ++t) {
    const Eigen::RowVector3d n = areaNormal(mesh, t).transpose();
    for (int k = 0; k < 3; ++k)
      normals.row(mesh.faces(t, k)) += n;
  }
  normaliseRows(normals);
  return normals;
}

Vertices faceNormals(const TriangleMesh& mesh) {
  Vertices normals(mesh.faces.rows(), 3);
  for (Eigen::Index t = 0; t < mesh.faces.rows(); ++t)
    normals.row(t) = areaNormal(mesh, t).transpose();
  normaliseRows(normals);
  return normals;
}

} // namespace mensura
