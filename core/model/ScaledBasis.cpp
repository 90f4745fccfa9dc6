#include "core/model/ScaledBasis.h"

#include "core/common/MixedPrecision.h"

#include <stdexcept>

namespace mensura {

ScaledBasis scaledBasis(const ShapeSpace& space) {
  return (space.basis * space.sd.asDiagonal()).cast<float>();
}

namespace {
void check(const ShapeSpace& space, const ScaledBasis& basis) {
  if (basis.rows() != space.mean.size() || basis.cols() != space.sd.size())
    throw std::invalid_argument("scaled basis: it does not fit the shape space");
}
} // namespace

Vertices shapeFromNormalised(const ShapeSpace& space, const ScaledBasis& basis,
                             const Eigen::VectorXd& z) {
  check(space, basis);
  if (z.size() != basis.cols())
    throw std::invalid_argument("shapeFromNormalised: wrong number of weights");
  Vertices out(space.mean.size() / 3, 3);
  multiplyRows(basis.data(), basis.rows(), basis.cols(), z.data(), out.data());
  asShapeVector(out) += space.mean;
  return out;
}

Eigen::VectorXd normalisedOfShape(const ShapeSpace& space, const ScaledBasis& basis,
                                  const Vertices& vertices) {
  check(space, basis);
  if (vertices.size() != space.mean.size())
    throw std::invalid_argument("normalisedOfShape: wrong vertex count");
  const Eigen::Index k = basis.cols();
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(k);
  const double* x = vertices.data();
  for (Eigen::Index i = 0; i < basis.rows(); ++i) {
    const double d = x[i] - space.mean[i];
    const float* row = basis.data() + i * k;
    for (Eigen::Index j = 0; j < k; ++j)
      sum[j] += d * double(row[j]);
  }
  return sum.cwiseQuotient(space.sd.cwiseProduct(space.sd));
}

} // namespace mensura
