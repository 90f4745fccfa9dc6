#pragma once
// The covariance function of each view of the shared GPLVM (Ek et al. 2007; Lawrence 2005):
//   k(x, x') = variance * exp(-inverseWidth / 2 |x - x'|^2) + bias + noise * [x == x'],
// an RBF for smooth dependence on the latent point, a bias for the offset shared by all
// outputs, and white noise for what the latent space does not explain. The parameters are
// kept as logarithms so that an unconstrained optimiser keeps them positive.

#include <Eigen/Core>
#include <cmath>

namespace mensura::eval {

struct RbfBiasWhiteKernel {
  // Logarithms of the parameters, in this order in `vector()`.
  double logVariance = 0.0;
  double logInverseWidth = 0.0;
  double logBias = std::log(0.1);
  double logNoise = std::log(0.1);

  // A floor added to the noise so that K stays well conditioned however small it gets.
  static constexpr double noiseFloor = 1e-6;

  static constexpr int parameterCount = 4;
  Eigen::Vector4d vector() const { return {logVariance, logInverseWidth, logBias, logNoise}; }
  static RbfBiasWhiteKernel fromVector(const Eigen::Vector4d& v) { return {v(0), v(1), v(2), v(3)}; }

  double variance() const { return std::exp(logVariance); }
  double inverseWidth() const { return std::exp(logInverseWidth); }
  double bias() const { return std::exp(logBias); }
  double noise() const { return std::exp(logNoise) + noiseFloor; }

  // latents: in, n x q. The RBF part alone, n x n (the gradients need it separately).
  Eigen::MatrixXd rbf(const Eigen::MatrixXd& latents) const;
  // K = rbf + bias + noise I (n x n).
  Eigen::MatrixXd covariance(const Eigen::MatrixXd& latents) const;
  // k(x, x_j) for one point x (q) against the n training latents, without noise (n).
  Eigen::VectorXd cross(const Eigen::VectorXd& x, const Eigen::MatrixXd& latents) const;
  // k(x, x) of a new observation: variance + bias + noise.
  double selfCovariance() const { return variance() + bias() + noise(); }
};

// Squared distances |x_i - x_j|^2 of the rows of `latents` (n x n).
Eigen::MatrixXd squaredDistances(const Eigen::MatrixXd& latents);

} // namespace mensura::eval
