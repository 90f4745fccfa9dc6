#include "render/SurfaceDifference.h"

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

namespace mensura::render {

Vertices vertexNormals(const Vertices& vertices, const Faces& faces) {
  Vertices normals = Vertices::Zero(vertices.rows(), 3);
  const int n = static_cast<int>(vertices.rows());
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    const int a = faces(f, 0), b = faces(f, 1), c = faces(f, 2);
    if (a < 0 || b < 0 || c < 0 || a >= n || b >= n || c >= n)
      throw std::invalid_argument("face " + std::to_string(f) + " refers to a vertex out of range");
    // The cross product's length is twice the area: area weighting for free.
    const Eigen::RowVector3d ab = vertices.row(b) - vertices.row(a);
    const Eigen::RowVector3d w = ab.cross(vertices.row(c) - vertices.row(a));
    normals.row(a) += w;
    normals.row(b) += w;
    normals.row(c) += w;
  }
  for (Eigen::Index i = 0; i < normals.rows(); ++i) {
    const double length = normals.row(i).norm();
    if (length > 0) normals.row(i) /= length;
  }
  return normals;
}

Eigen::VectorXd signedDistance(const Vertices& shape, const Vertices& reference,
                               const Faces& faces) {
  if (shape.rows() != reference.rows())
    throw std::invalid_argument("the reference has " + std::to_string(reference.rows()) +
                                " vertices, the body " + std::to_string(shape.rows()));
  const Vertices normals = vertexNormals(reference, faces);
  return ((shape - reference).array() * normals.array()).rowwise().sum();
}

} // namespace mensura::render
