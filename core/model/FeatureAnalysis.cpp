#include "core/model/FeatureAnalysis.h"

#include "core/model/NegligibleSpread.h"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace mensura {

FeatureAnalysis fitFeatureAnalysis(const Eigen::MatrixXd& measurements,
                                   const Eigen::MatrixXd& weights) {
  const Eigen::Index n = measurements.rows();
  const Eigen::Index m = measurements.cols();
  if (n < 2) throw std::invalid_argument("feature analysis needs at least two subjects");
  if (weights.rows() != n)
    throw std::invalid_argument("feature analysis: measurements and weights differ in rows");
  if (!measurements.allFinite() || !weights.allFinite())
    throw std::invalid_argument("feature analysis: non-finite input");

  // Standardise: x = (P - mean) / sd; a constant measurement keeps sd = 1 (its column is 0).
  const Eigen::RowVectorXd pMean = measurements.colwise().mean();
  const Eigen::MatrixXd pc = measurements.rowwise() - pMean;
  Eigen::RowVectorXd pSd = (pc.colwise().squaredNorm() / static_cast<double>(n - 1)).cwiseSqrt();
  for (Eigen::Index j = 0; j < m; ++j)
    if (!(pSd(j) > 1e-12 * (std::abs(pMean(j)) + 1.0))) pSd(j) = 1.0;
  const Eigen::MatrixXd x = pc.array().rowwise() / pSd.array();
  const Eigen::RowVectorXd zMean = weights.colwise().mean();
  const Eigen::MatrixXd z = weights.rowwise() - zMean;

  // x = U S V^T. The ridge fit is B = V diag(s / (s^2 + a)) U^T z, its hat matrix
  // U diag(s^2 / (s^2 + a)) U^T, so GCV needs only q = U^T z per alpha.
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(x, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  const Eigen::MatrixXd q = svd.matrixU().transpose() * z;
  const double sMax = s.size() > 0 ? s(0) : 0.0;
  Eigen::Index rank = 0; // the directions that are not negligible
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s(i) > kNegligibleSpread * sMax) ++rank;

  // GCV of component c's ridge regression: n |z_c - H z_c|^2 / (n - 1 - tr H)^2.
  const auto gcv = [&](Eigen::Index c, double alpha) {
    double residual = z.col(c).squaredNorm() - q.col(c).head(rank).squaredNorm();
    double dof = 0.0;
    for (Eigen::Index i = 0; i < rank; ++i) {
      const double s2 = s(i) * s(i);
      const double shrink = alpha / (s2 + alpha);
      residual += shrink * shrink * q(i, c) * q(i, c);
      dof += s2 / (s2 + alpha);
    }
    const double denominator = static_cast<double>(n - 1) - dof;
    if (denominator <= 1e-9) return std::numeric_limits<double>::infinity();
    return static_cast<double>(n) * std::max(residual, 0.0) / (denominator * denominator);
  };

  FeatureAnalysis fa;
  const Eigen::Index k = z.cols();
  fa.componentRidges.resize(k);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(m, k); // coefficients for standardised inputs
  for (Eigen::Index c = 0; c < k; ++c) {
    double bestAlpha = 0.0;
    double bestScore = gcv(c, 0.0);
    for (int step = -120; step <= 20 && sMax > 0.0; ++step) {
      const double alpha = sMax * sMax * std::pow(10.0, step / 10.0);
      if (const double score = gcv(c, alpha); score < bestScore) {
        bestScore = score;
        bestAlpha = alpha;
      }
    }
    fa.componentRidges(c) = bestAlpha;
    for (Eigen::Index i = 0; i < rank; ++i)
      b.col(c) += svd.matrixV().col(i) * (s(i) / (s(i) * s(i) + bestAlpha) * q(i, c));
  }
  std::vector<double> sorted(fa.componentRidges.data(), fa.componentRidges.data() + k);
  std::nth_element(sorted.begin(), sorted.begin() + k / 2, sorted.end());
  fa.ridge = k > 0 ? sorted[std::size_t(k / 2)] : 0.0;

  // Back to raw millimetres: z = B^T ((P - mean) / sd) + zMean.
  fa.coefficients.resize(k, m + 1);
  const Eigen::MatrixXd linear = (b.array().colwise() / pSd.transpose().array()).transpose();
  fa.coefficients.leftCols(m) = linear;
  fa.coefficients.col(m) = zMean.transpose() - linear * pMean.transpose();
  return fa;
}

Eigen::VectorXd normalisedWeights(const FeatureAnalysis& fa, const Eigen::VectorXd& measurements) {
  const Eigen::Index m = fa.coefficients.cols() - 1;
  if (measurements.size() != m)
    throw std::invalid_argument("feature analysis: wrong number of measurements");
  return fa.coefficients.leftCols(m) * measurements + fa.coefficients.col(m);
}

Eigen::VectorXd clampWeights(const Eigen::VectorXd& normalised, double l) {
  return normalised.cwiseMax(-l).cwiseMin(l);
}

} // namespace mensura
