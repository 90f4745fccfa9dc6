#include "core/model/BoundaryManikins.h"

#include "core/common/ChiSquared.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <stdexcept>

namespace mensura {

ManikinFamily boundaryManikins(const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance,
                               double coverage, ManikinLayout layout) {
  const int k = int(mean.size());
  if (k < 1) throw std::invalid_argument("manikins: no key measurement");
  if (covariance.rows() != k || covariance.cols() != k)
    throw std::invalid_argument("manikins: the covariance is not k x k");
  if (!(coverage > 0.0 && coverage < 1.0))
    throw std::invalid_argument("manikins: the coverage must lie between 0 and 1");
  if (layout == ManikinLayout::Corners && k > 10)
    throw std::invalid_argument("manikins: corners of more than 10 measurements (2^k bodies)");
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(covariance);
  if (eigen.info() != Eigen::Success || !(eigen.eigenvalues().minCoeff() > 0.0))
    throw std::invalid_argument("manikins: the covariance of the key measurements is singular");
  // Principal axes scaled by their SDs, largest first.
  const Eigen::MatrixXd axes =
      (eigen.eigenvectors() * eigen.eigenvalues().cwiseSqrt().asDiagonal()).rowwise().reverse();

  ManikinFamily family;
  family.radius = std::sqrt(chiSquaredQuantile(coverage, k));
  if (layout == ManikinLayout::AxisEnds) {
    family.values.resize(2 * k, k);
    for (int i = 0; i < k; ++i)
      for (const int sign : {+1, -1}) {
        const int row = 2 * i + (sign < 0);
        family.values.row(row) = (mean + sign * family.radius * axes.col(i)).transpose();
        family.names.push_back("axis " + std::to_string(i + 1) + (sign > 0 ? " +" : " -"));
      }
  } else {
    const int count = 1 << k;
    family.values.resize(count, k);
    for (int c = 0; c < count; ++c) {
      Eigen::VectorXd s(k);
      std::string name = "corner";
      for (int i = 0; i < k; ++i) {
        s[i] = (c >> i) & 1 ? -1.0 : 1.0;
        name += s[i] > 0 ? " +" : " -";
      }
      family.values.row(c) = (mean + family.radius / std::sqrt(double(k)) * axes * s).transpose();
      family.names.push_back(name);
    }
  }
  return family;
}

} // namespace mensura
