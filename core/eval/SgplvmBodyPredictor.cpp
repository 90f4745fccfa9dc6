#include "core/eval/SgplvmBodyPredictor.h"

#include "core/eval/ShapeSpaceCheck.h"
#include "core/model/ShapeSpace.h"

#include <stdexcept>

namespace mensura::eval {
namespace {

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
    : model_(std::move(model)), kept_(componentsCarrying(model_->shapeSpace.sd, varianceShare)),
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
