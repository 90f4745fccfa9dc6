#include "core/model/ShapeSpace.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <stdexcept>

namespace mensura {
namespace {

// Coordinates per block: big enough for efficient products, small enough that one block of
// all n shapes stays a few tens of MB.
constexpr Eigen::Index blockSize = 4096;

// Rows = shapes, columns = coordinates [begin, begin + size), minus the mean.
Eigen::MatrixXd centredBlock(const std::vector<const Vertices*>& shapes,
                             const Eigen::VectorXd& mean, Eigen::Index begin, Eigen::Index size) {
  Eigen::MatrixXd block(static_cast<Eigen::Index>(shapes.size()), size);
  for (std::size_t i = 0; i < shapes.size(); ++i)
    block.row(static_cast<Eigen::Index>(i)) =
        (asShapeVector(*shapes[i]).segment(begin, size) - mean.segment(begin, size)).transpose();
  return block;
}

} // namespace

PrincipalComponents principalComponents(const std::vector<const Vertices*>& shapes,
                                        double varianceShare, const CancellationToken& cancel) {
  if (shapes.size() < 2) throw std::invalid_argument("PCA needs at least two shapes");
  if (!(varianceShare > 0.0 && varianceShare <= 1.0))
    throw std::invalid_argument("the variance share must be in (0, 1]");
  const Eigen::Index n = static_cast<Eigen::Index>(shapes.size());
  const Eigen::Index dims = shapes.front()->size();
  for (const Vertices* s : shapes)
    if (s->size() != dims) throw std::invalid_argument("PCA shapes differ in vertex count");

  Eigen::VectorXd mean = Eigen::VectorXd::Zero(dims);
  for (const Vertices* s : shapes)
    mean += asShapeVector(*s);
  mean /= static_cast<double>(n);

  // Gram matrix G = D D^T of the centred shapes D (n x 3m), accumulated block by block.
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index begin = 0; begin < dims; begin += blockSize) {
    cancel.throwIfCancelled();
    const Eigen::MatrixXd d = centredBlock(shapes, mean, begin, std::min(blockSize, dims - begin));
    gram.selfadjointView<Eigen::Lower>().rankUpdate(d);
  }
  gram = gram.selfadjointView<Eigen::Lower>();

  // G = U diag(e) U^T; the principal directions are D^T U e^{-1/2}, the weights U e^{1/2}.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(gram);
  if (eigen.info() != Eigen::Success) throw std::runtime_error("PCA eigen-decomposition failed");
  const Eigen::VectorXd values = eigen.eigenvalues().reverse();
  const Eigen::MatrixXd vectors = eigen.eigenvectors().rowwise().reverse();
  const double largest = values(0);
  // Rounding alone leaves ~ (eps |x|)^2 per coordinate; anything near that is no variance.
  if (!(largest > 1e-24 * static_cast<double>(n) * mean.squaredNorm()))
    throw std::invalid_argument("PCA shapes are all identical");

  const double total = values.cwiseMax(0.0).sum();
  Eigen::Index k = 0;
  double explained = 0.0;
  while (k < n - 1 && values(k) > 1e-10 * largest) {
    explained += values(k);
    ++k;
    if (varianceShare < 1.0 && explained >= varianceShare * total) break;
  }

  PrincipalComponents pc;
  pc.space.mean = std::move(mean);
  pc.space.sd = (values.head(k) / static_cast<double>(n - 1)).cwiseSqrt();
  const Eigen::MatrixXd u = vectors.leftCols(k);
  const Eigen::VectorXd invRoot = values.head(k).cwiseSqrt().cwiseInverse();
  pc.space.basis.resize(dims, k);
  for (Eigen::Index begin = 0; begin < dims; begin += blockSize) {
    cancel.throwIfCancelled();
    const Eigen::Index size = std::min(blockSize, dims - begin);
    const Eigen::MatrixXd d = centredBlock(shapes, pc.space.mean, begin, size);
    pc.space.basis.middleRows(begin, size).noalias() = d.transpose() * u * invRoot.asDiagonal();
  }
  pc.weights = u * values.head(k).cwiseSqrt().asDiagonal();

  // Sign convention: the largest-magnitude entry of each direction is positive.
  for (Eigen::Index c = 0; c < k; ++c) {
    Eigen::Index at = 0;
    pc.space.basis.col(c).cwiseAbs().maxCoeff(&at);
    if (pc.space.basis(at, c) < 0.0) {
      pc.space.basis.col(c) *= -1.0;
      pc.weights.col(c) *= -1.0;
    }
  }
  return pc;
}

Vertices shapeFromWeights(const ShapeSpace& space, const Eigen::VectorXd& weights) {
  if (weights.size() != space.basis.cols())
    throw std::invalid_argument("shapeFromWeights: wrong number of weights");
  Vertices v(space.mean.size() / 3, 3);
  asShapeVector(v) = space.mean;
  asShapeVector(v).noalias() += space.basis * weights;
  return v;
}

Eigen::VectorXd weightsOfShape(const ShapeSpace& space, const Vertices& vertices) {
  if (vertices.size() != space.mean.size())
    throw std::invalid_argument("weightsOfShape: the shape has the wrong vertex count");
  return space.basis.transpose() * (asShapeVector(vertices) - space.mean);
}

int componentsCarrying(const Eigen::VectorXd& sd, double share) {
  if (!(share > 0.0 && share <= 1.0))
    throw std::invalid_argument("componentsCarrying: the variance share must be in (0, 1]");
  const Eigen::VectorXd variance = sd.array().square();
  const double total = variance.sum();
  double sum = 0.0;
  for (Eigen::Index i = 0; i < variance.size(); ++i) {
    sum += variance(i);
    if (sum >= share * total * (1.0 - 1e-12)) return int(i + 1);
  }
  return int(variance.size());
}

} // namespace mensura
