#include "core/fit/SmoothnessEnergy.h"

#include <stdexcept>

namespace mensura {

SmoothnessEnergy::SmoothnessEnergy(const MeshTopology& topology)
    : vertexCount_(topology.vertexCount()) {
  edges_.reserve(std::size_t(topology.edgeCount()));
  for (int e = 0; e < topology.edgeCount(); ++e)
    edges_.push_back(topology.edge(e));
}

double SmoothnessEnergy::value(const Vertices& displacement) const {
  if (displacement.rows() != vertexCount_)
    throw std::invalid_argument("SmoothnessEnergy: wrong vertex count");
  double e = 0.0;
  for (const auto& [a, b] : edges_)
    e += (displacement.row(a) - displacement.row(b)).squaredNorm();
  return 2.0 * e;
}

double SmoothnessEnergy::value(const Vertices& displacement, Vertices& gradient) const {
  if (displacement.rows() != vertexCount_)
    throw std::invalid_argument("SmoothnessEnergy: wrong vertex count");
  gradient.setZero(vertexCount_, 3);
  double e = 0.0;
  for (const auto& [a, b] : edges_) {
    const Eigen::RowVector3d d = displacement.row(a) - displacement.row(b);
    e += d.squaredNorm();
    gradient.row(a) += 4.0 * d;
    gradient.row(b) -= 4.0 * d;
  }
  return 2.0 * e;
}

void SmoothnessEnergy::applyLaplacian(const Vertices& displacement, Vertices& out) const {
  out.setZero(vertexCount_, 3);
  for (const auto& [a, b] : edges_) {
    const Eigen::RowVector3d d = displacement.row(a) - displacement.row(b);
    out.row(a) += d;
    out.row(b) -= d;
  }
}

Eigen::SparseMatrix<double> SmoothnessEnergy::laplacian() const {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(4 * edges_.size());
  for (const auto& [a, b] : edges_) {
    t.emplace_back(a, b, -1.0);
    t.emplace_back(b, a, -1.0);
    t.emplace_back(a, a, 1.0);
    t.emplace_back(b, b, 1.0);
  }
  Eigen::SparseMatrix<double> l(vertexCount_, vertexCount_);
  l.setFromTriplets(t.begin(), t.end());
  return l;
}

} // namespace mensura
