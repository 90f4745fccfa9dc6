#pragma once
// The synthetic input protocols of paper §5.1, drawn from the Gaussian N(mu, Sigma) fitted to
// the training measurements:
//   S_close  samples of N(mu, Sigma) itself (most look like training subjects);
//   S_k      points on the ellipsoid at Mahalanobis distance k, mu + k L u, with Sigma = L L^T
//            and u uniform on the unit sphere (farther from the training set as k grows).
// Sigma is usually singular (a symmetric population has equal left and right lengths), so L is
// the M x r factor V_r D_r^(1/2) over the r eigenvalues above 1e-10 of the largest, u lives on
// the unit sphere of R^r, and Mahalanobis distances use the pseudo-inverse. Then every S_k
// sample is at distance exactly k. Draws are deterministic for a seed on every platform.

#include "core/model/Model.h"

#include <Eigen/Core>
#include <cstdint>

namespace mensura::eval {

class MeasurementGaussian {
public:
  // statistics: in, mean (M) and covariance (M x M, symmetric positive semi-definite, not
  // all zero). Throws std::invalid_argument for mismatched sizes or a zero covariance.
  explicit MeasurementGaussian(const MeasurementStatistics& statistics);
  MeasurementGaussian(Eigen::VectorXd mean, const Eigen::MatrixXd& covariance);

  const Eigen::VectorXd& mean() const { return mean_; }
  const Eigen::MatrixXd& factor() const { return factor_; } // L: M x rank, Sigma ~ L L^T
  int rank() const { return static_cast<int>(factor_.cols()); }

  // sqrt((x - mu)^T Sigma^+ (x - mu)), the distance of the projection onto Sigma's range.
  double mahalanobis(const Eigen::VectorXd& x) const;

  // count x M: row i is one draw. Rows with an entry <= 0 (no body has a negative length; only
  // possible far out) are redrawn, so that every row is a valid prediction input.
  Eigen::MatrixXd sampleClose(int count, std::uint64_t seed) const;
  // count x M, every row at Mahalanobis distance k > 0 (same redraw rule).
  Eigen::MatrixXd sampleShell(double k, int count, std::uint64_t seed) const;

private:
  Eigen::VectorXd mean_;
  Eigen::MatrixXd factor_;  // M x r
  Eigen::MatrixXd whitener_; // r x M: D_r^(-1/2) V_r^T, so |whitener (x - mu)| is the distance
};

} // namespace mensura::eval
