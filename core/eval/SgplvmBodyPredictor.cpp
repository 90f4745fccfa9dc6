#include "core/eval/SgplvmBodyPredictor.h"

#include "core/model/ShapeSpace.h"

#include <stdexcept>

namespace mensura::eval {
namespace {

int componentsFor(const Eigen::VectorXd& sd, double share) {
  if (!(share > 0.0 && share <= 1.0))
    throw std::invalid_argument("SgplvmBodyPredictor: the variance share must be in (0, 1]");
  const Eigen::VectorXd variance = sd.array().square();
  const double total = variance.sum();
  double sum = 0.0;
  for (Eigen::Index i = 0; i < variance.size(); ++i) {
    sum += variance(i);
    if (sum >= share * total * (1.0 - 1e-12)) return int(i + 1);
  }
  return int(variance.size());
}

std::vector<GplvmView> viewsOf(const Model& model, const Eigen::MatrixXd& weights, int kept) {
  if (weights.rows() != model.trainingMeasurements.rows() ||
      weights.cols() != model.componentCount())
    throw std::invalid_argument("SgplvmBodyPredictor: one row of PCA weights per training "
                                "subject expected");
  return {{model.trainingMeasurements, GplvmView::Scaling::PerColumn},
          {weights.leftCols(kept), GplvmView::Scaling::Whole}};
}

} // namespace

SgplvmBodyPredictor::SgplvmBodyPredictor(std::shared_ptr<const Model> model,
                                         const Eigen::MatrixXd& trainingWeights,
                                         const SharedGplvmOptions& options, double varianceShare)
    : model_(std::move(model)), kept_(componentsFor(model_->shapeSpace.sd, varianceShare)),
      gplvm_(viewsOf(*model_, trainingWeights, kept_), options) {}

Eigen::VectorXd SgplvmBodyPredictor::weights(const Targets& targets) const {
  const int m = model_->measurementCount();
  if (int(targets.size()) != m)
    throw std::invalid_argument("SgplvmBodyPredictor: one target per measurement expected");
  Eigen::VectorXd values = Eigen::VectorXd::Zero(m);
  std::vector<bool> given(std::size_t(m), false);
  for (int i = 0; i < m; ++i)
    if (const auto& t = targets[std::size_t(i)]) {
      values(i) = *t;
      given[std::size_t(i)] = true;
    }
  Eigen::VectorXd w = Eigen::VectorXd::Zero(model_->componentCount());
  w.head(kept_) = gplvm_.predict(0, values, given, 1);
  return w;
}

Vertices SgplvmBodyPredictor::predict(const Targets& targets) const {
  return shapeFromWeights(model_->shapeSpace, weights(targets));
}

Eigen::MatrixXd trainingWeights(const Model& model, const std::vector<const Vertices*>& subjects) {
  Eigen::MatrixXd w(Eigen::Index(subjects.size()), model.componentCount());
  for (std::size_t i = 0; i < subjects.size(); ++i)
    w.row(Eigen::Index(i)) = weightsOfShape(model.shapeSpace, *subjects[i]).transpose();
  return w;
}

} // namespace mensura::eval
