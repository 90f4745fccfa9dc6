#include "core/eval/RbfBiasWhiteKernel.h"

namespace mensura::eval {

Eigen::MatrixXd squaredDistances(const Eigen::MatrixXd& latents) {
  const Eigen::VectorXd norms = latents.rowwise().squaredNorm();
  Eigen::MatrixXd d = -2.0 * latents * latents.transpose();
  d.colwise() += norms;
  d.rowwise() += norms.transpose();
  d.diagonal().setZero();
  return d.cwiseMax(0.0);
}

Eigen::MatrixXd RbfBiasWhiteKernel::rbf(const Eigen::MatrixXd& latents) const {
  return variance() * (-0.5 * inverseWidth() * squaredDistances(latents)).array().exp().matrix();
}

Eigen::MatrixXd RbfBiasWhiteKernel::covariance(const Eigen::MatrixXd& latents) const {
  Eigen::MatrixXd k = rbf(latents).array() + bias();
  k.diagonal().array() += noise();
  return k;
}

Eigen::VectorXd RbfBiasWhiteKernel::cross(const Eigen::VectorXd& x,
                                          const Eigen::MatrixXd& latents) const {
  const Eigen::VectorXd d2 = (latents.rowwise() - x.transpose()).rowwise().squaredNorm();
  return (variance() * (-0.5 * inverseWidth() * d2).array().exp() + bias()).matrix();
}

} // namespace mensura::eval
