#include "core/model/Roughness.h"

#include <stdexcept>

namespace mensura {

double laplacianEnergy(const MeshTopology& topology, const Vertices& vertices) {
  if (vertices.rows() != topology.vertexCount())
    throw std::invalid_argument("laplacianEnergy: vertex count differs from the topology");
  double energy = 0.0;
  for (int v = 0; v < topology.vertexCount(); ++v) {
    const auto ring = topology.neighbours(v);
    if (ring.empty()) continue;
    Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
    for (const int w : ring)
      mean += vertices.row(w);
    mean /= static_cast<double>(ring.size());
    energy += (vertices.row(v) - mean).squaredNorm();
  }
  return energy;
}

} // namespace mensura
