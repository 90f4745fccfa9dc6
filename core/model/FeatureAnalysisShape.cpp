#include "core/model/FeatureAnalysisShape.h"

#include "core/common/MixedPrecision.h"

#include <algorithm>
#include <stdexcept>
#include <utility>
#include <vector>

namespace mensura {

FeatureAnalysisShape::FeatureAnalysisShape(const Model& model, const ScaledBasis& basis) {
  const ShapeSpace& space = model.shapeSpace;
  const Eigen::MatrixXd& c = model.featureAnalysis.coefficients;
  const Eigen::Index k = space.sd.size(), m = model.measurementCount();
  if (basis.rows() != space.mean.size() || basis.cols() != k)
    throw std::invalid_argument("feature-analysis shape: the basis does not fit the shape space");
  if (c.rows() != k || c.cols() != m + 1 || model.measurementStatistics.mean.size() != m)
    throw std::invalid_argument(
        "feature-analysis shape: the feature analysis does not fit the model's measurements");
  measurementMean_ = model.measurementStatistics.mean;
  const Eigen::MatrixXd measurementColumns = c.leftCols(m);
  const Eigen::VectorXd meanWeights = measurementColumns * measurementMean_ + c.col(m);
  mean_ = origin_ = space.mean;
  composed_.resize(basis.rows(), m);
  // In blocks of rows, so the double copy of B stays small; in double, so D is B C_P rounded
  // once to float rather than a float sum of k rounded products.
  constexpr Eigen::Index block = 1024;
  for (Eigen::Index r = 0; r < basis.rows(); r += block) {
    const Eigen::Index rows = std::min(block, basis.rows() - r);
    const Eigen::MatrixXd b = basis.middleRows(r, rows).cast<double>();
    origin_.segment(r, rows) += b * meanWeights;
    composed_.middleRows(r, rows) = (b * measurementColumns).cast<float>();
  }
}

Vertices FeatureAnalysisShape::shape(const ScaledBasis& basis, const Eigen::VectorXd& measurements,
                                     const Eigen::VectorXd& unclamped,
                                     const Eigen::VectorXd& clamped) const {
  const Eigen::Index k = basis.cols(), m = composed_.cols();
  if (basis.rows() != composed_.rows() || measurements.size() != m || unclamped.size() != k ||
      clamped.size() != k)
    throw std::invalid_argument("feature-analysis shape: wrong basis, measurement or weight count");
  std::vector<std::pair<Eigen::Index, double>> corrections; // (component, clamped - unclamped)
  for (Eigen::Index j = 0; j < k; ++j)
    if (clamped(j) != unclamped(j)) corrections.emplace_back(j, clamped(j) - unclamped(j));
  Vertices out(composed_.rows() / 3, 3);
  double* x = out.data(); // row-major: coordinate r of the flattened shape
  if (16 * Eigen::Index(corrections.size()) > k) {
    multiplyRows(basis.data(), basis.rows(), k, clamped.data(), x);
    asShapeVector(out) += mean_;
    return out;
  }
  const Eigen::VectorXd offset = measurements - measurementMean_;
  multiplyRows(composed_.data(), composed_.rows(), m, offset.data(), x);
  for (Eigen::Index r = 0; r < composed_.rows(); ++r) {
    const float* row = basis.data() + r * k;
    for (const auto& [j, delta] : corrections)
      x[r] += double(row[j]) * delta;
    x[r] += origin_[r];
  }
  return out;
}

} // namespace mensura
