#include "core/model/MeasurementInference.h"

#include "core/model/NegligibleSpread.h"

#include <Eigen/Eigenvalues>

#include <stdexcept>

namespace mensura {

MeasurementStatistics measurementStatistics(const Eigen::MatrixXd& measurements) {
  const Eigen::Index n = measurements.rows();
  if (n < 2) throw std::invalid_argument("measurement statistics need at least two subjects");
  MeasurementStatistics stats;
  stats.mean = measurements.colwise().mean().transpose();
  const Eigen::MatrixXd centred = measurements.rowwise() - stats.mean.transpose();
  stats.covariance = centred.transpose() * centred / static_cast<double>(n - 1);
  stats.min = measurements.colwise().minCoeff().transpose();
  stats.max = measurements.colwise().maxCoeff().transpose();
  return stats;
}

InferredMeasurements inferMeasurements(const MeasurementStatistics& statistics,
                                       const std::vector<std::optional<double>>& given) {
  const Eigen::Index m = statistics.mean.size();
  if (static_cast<Eigen::Index>(given.size()) != m)
    throw std::invalid_argument("inferMeasurements: one entry per measurement expected");
  std::vector<Eigen::Index> g, u;
  for (Eigen::Index i = 0; i < m; ++i)
    (given[static_cast<std::size_t>(i)] ? g : u).push_back(i);

  InferredMeasurements out;
  out.values = statistics.mean;
  out.inferred.assign(static_cast<std::size_t>(m), true);
  out.sd = statistics.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  for (Eigen::Index i : g) {
    out.values(i) = *given[static_cast<std::size_t>(i)];
    out.inferred[static_cast<std::size_t>(i)] = false;
    out.sd(i) = 0.0;
  }
  if (g.empty() || u.empty()) return out;

  const Eigen::Index ng = static_cast<Eigen::Index>(g.size());
  // Work with correlations, so the cut-off does not depend on the measurements' units.
  Eigen::VectorXd scale(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double var = statistics.covariance(i, i);
    scale(i) = var > 0.0 ? 1.0 / std::sqrt(var) : 0.0;
  }
  Eigen::MatrixXd sgg(ng, ng);
  Eigen::VectorXd deviation(ng);
  for (Eigen::Index a = 0; a < ng; ++a) {
    deviation(a) = (out.values(g[a]) - statistics.mean(g[a])) * scale(g[a]);
    for (Eigen::Index b = 0; b < ng; ++b)
      sgg(a, b) = statistics.covariance(g[a], g[b]) * scale(g[a]) * scale(g[b]);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(sgg);
  const Eigen::VectorXd lambda = eigen.eigenvalues();
  // Eigenvalues are variances: the negligible spread squared.
  const double cutoff = kNegligibleSpread * kNegligibleSpread * std::max(lambda.maxCoeff(), 0.0);
  Eigen::VectorXd inverse = lambda; // of the kept eigenvalues, 0 for the negligible ones
  for (Eigen::Index i = 0; i < ng; ++i) inverse(i) = lambda(i) > cutoff ? 1.0 / lambda(i) : 0.0;
  // S_gg^+ (P_g - mu_g), in correlation units.
  const Eigen::VectorXd solved =
      eigen.eigenvectors() * inverse.asDiagonal() * (eigen.eigenvectors().transpose() * deviation);

  for (Eigen::Index i : u) {
    if (scale(i) == 0.0) continue; // a constant measurement stays at its mean
    Eigen::VectorXd rug(ng); // correlations of i with the given ones
    for (Eigen::Index a = 0; a < ng; ++a)
      rug(a) = statistics.covariance(i, g[a]) * scale(i) * scale(g[a]);
    out.values(i) += rug.dot(solved) / scale(i);
    // Conditional variance in correlation units: 1 - r_ug S_gg^+ r_gu.
    const Eigen::VectorXd projected = eigen.eigenvectors().transpose() * rug;
    const double explained = projected.dot(inverse.asDiagonal() * projected);
    out.sd(i) = std::sqrt(std::max(1.0 - explained, 0.0)) / scale(i);
  }
  return out;
}

} // namespace mensura
