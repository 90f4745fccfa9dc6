#include "core/measure/EnclosedVolume.h"

#include <Eigen/Geometry>

namespace mensura {

double enclosedVolume(const Faces& faces, const Vertices& vertices) {
  if (vertices.rows() == 0) return 0.0;
  const Eigen::RowVector3d origin = vertices.colwise().mean();
  double sixTimes = 0.0;
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    const Eigen::Vector3d a = (vertices.row(faces(f, 0)) - origin).transpose();
    const Eigen::Vector3d b = (vertices.row(faces(f, 1)) - origin).transpose();
    const Eigen::Vector3d c = (vertices.row(faces(f, 2)) - origin).transpose();
    sixTimes += a.dot(b.cross(c));
  }
  return sixTimes / 6.0;
}

double enclosedVolumeGradient(const Faces& faces, const Vertices& vertices, Vertices& gradient) {
  gradient.setZero(vertices.rows(), 3);
  if (vertices.rows() == 0) return 0.0;
  // The centroid moves with every vertex too; d/dV[i] of sum over faces of the triple products
  // relative to o is the face terms plus -(1/n) times their sum over all corners, which is zero
  // when the mesh is closed. Keeping it makes the gradient exact for open meshes as well.
  const Eigen::RowVector3d origin = vertices.colwise().mean();
  Eigen::RowVector3d total = Eigen::RowVector3d::Zero();
  double sixTimes = 0.0;
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    const int ia = faces(f, 0), ib = faces(f, 1), ic = faces(f, 2);
    const Eigen::RowVector3d a = vertices.row(ia) - origin;
    const Eigen::RowVector3d b = vertices.row(ib) - origin;
    const Eigen::RowVector3d c = vertices.row(ic) - origin;
    const Eigen::RowVector3d ga = b.cross(c), gb = c.cross(a), gc = a.cross(b);
    sixTimes += a.dot(ga);
    gradient.row(ia) += ga;
    gradient.row(ib) += gb;
    gradient.row(ic) += gc;
    total += ga + gb + gc;
  }
  gradient.rowwise() -= total / double(vertices.rows());
  gradient /= 6.0;
  return sixTimes / 6.0;
}

} // namespace mensura
