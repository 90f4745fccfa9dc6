#pragma once
// The paper's SGPLVM baseline on bodies: a shared GPLVM whose two views are the training
// subjects' measurements (each column scaled to unit variance) and their PCA weights (one scale
// for all, so that a component matters as much as its variance). A body is predicted by finding
// the latent point that explains the given measurements and taking the PCA view's mean there.
// Unlike feature analysis and stage 1, nothing clamps the weights; the GP mean shrinks towards
// the training mean far from the data instead. Made once; predict() is const and thread-safe.

#include "core/eval/SharedGplvm.h"
#include "core/fit/Prediction.h"
#include "core/model/Model.h"

#include <memory>

namespace mensura::eval {

class SgplvmBodyPredictor {
public:
  // model:           in, shared (kept); its trainingMeasurements are the measurement view
  // trainingWeights: in, n x k, row i the PCA weights of training subject i (same order)
  // varianceShare:   in, (0, 1]: the PCA view keeps the leading components that carry this
  //                  share of the shape variance; the rest are predicted as 0 (the mean)
  // Throws std::invalid_argument for mismatched sizes or options SharedGplvm refuses.
  SgplvmBodyPredictor(std::shared_ptr<const Model> model, const Eigen::MatrixXd& trainingWeights,
                      const SharedGplvmOptions& options = {}, double varianceShare = 0.999);

  // targets: in, one entry per model measurement; the set ones (at least one) are the
  // observation. Returns the PCA weights (k) of the prediction.
  Eigen::VectorXd weights(const Targets& targets) const;
  Vertices predict(const Targets& targets) const;

  const SharedGplvm& gplvm() const { return gplvm_; }
  int keptComponents() const { return kept_; }

private:
  std::shared_ptr<const Model> model_;
  int kept_ = 0;
  SharedGplvm gplvm_;
};

// The PCA weights of every training subject of `model` (rows in subject order), for the
// PCA view. subjects: in, the vertices the model was trained on, in training order.
Eigen::MatrixXd trainingWeights(const Model& model, const std::vector<const Vertices*>& subjects);

} // namespace mensura::eval
