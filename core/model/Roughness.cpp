#include "core/model/Roughness.h"

#include <stdexcept>

namespace mensura {

Eigen::VectorXd umbrellaMagnitudes(const MeshTopology& topology, const Vertices& vertices) {
  if (vertices.rows() != topology.vertexCount())
    throw std::invalid_argument("umbrellaMagnitudes: vertex count differs from the topology");
  Eigen::VectorXd out = Eigen::VectorXd::Zero(topology.vertexCount());
  for (int v = 0; v < topology.vertexCount(); ++v) {
    const auto ring = topology.neighbours(v);
    if (ring.empty()) continue;
    Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
    for (const int w : ring)
      mean += vertices.row(w);
    mean /= static_cast<double>(ring.size());
    out(v) = (vertices.row(v) - mean).norm();
  }
  return out;
}

double laplacianEnergy(const MeshTopology& topology, const Vertices& vertices) {
  if (vertices.rows() != topology.vertexCount())
    throw std::invalid_argument("laplacianEnergy: vertex count differs from the topology");
  return umbrellaMagnitudes(topology, vertices).squaredNorm();
}

} // namespace mensura
