#pragma once
// A shared Gaussian-process latent variable model (Ek, Torr & Lawrence 2007; Shon et al. 2005):
// one latent space X (n x q) from which every view Y_v (n x D_v) is a GP with its own
// RBF + bias + white kernel K_v. The paper's baseline uses two views, the body measurements and
// the PCA weights, and predicts a body by finding the latent point that best explains the given
// measurements, then taking the PCA view's GP mean there.
//
// Training minimises the joint negative log-likelihood
//   L = sum_v [ D_v/2 log|K_v| + 1/2 tr(K_v^-1 Y_v Y_v^T) + n D_v/2 log 2 pi ] + 1/2 |X|^2
// (the last term is the unit Gaussian prior on the latent points) over X and the logarithms of
// every kernel's parameters, by L-BFGS with analytic gradients. X starts at the PCA of the
// concatenated standardised views. Each view is centred and scaled inside the model (per column,
// or one factor for the whole view) and predictions are returned in the caller's units.
//
// Prediction of a latent point from a partial observation y_G of view v minimises
//   l(x) = |G|/2 log s2(x) + |y_G - mu_G(x)|^2 / (2 s2(x)) + 1/2 |x|^2,
// mu(x) = k(x)^T K^-1 Y and s2(x) = k(x, x) - k(x)^T K^-1 k(x), from the training latents of the
// nearest observations. Made once; predict() is const and thread-safe.

#include "core/eval/RbfBiasWhiteKernel.h"

#include <Eigen/Core>
#include <vector>

namespace mensura::eval {

struct GplvmView {
  enum class Scaling {
    PerColumn, // each column to unit variance (measurements in different units)
    Whole      // one factor, mean column variance 1 (PCA weights: keeps their relative sizes)
  };
  Eigen::MatrixXd data; // n x D
  Scaling scaling = Scaling::PerColumn;
};

struct SharedGplvmOptions {
  int latentDimensions = 6;     // q
  int trainingIterations = 600; // L-BFGS iterations over latents and kernel parameters
  int predictionIterations = 100;
  int predictionStarts = 3; // nearest training latents tried as starting points
};

class SharedGplvm {
public:
  // views: in, at least one view, each with the same n >= 3 rows and finite entries.
  // Throws std::invalid_argument for anything else.
  SharedGplvm(const std::vector<GplvmView>& views, const SharedGplvmOptions& options = {});

  int latentDimensions() const { return static_cast<int>(latents_.cols()); }
  const Eigen::MatrixXd& latents() const { return latents_; }
  const RbfBiasWhiteKernel& kernel(int view) const { return views_[std::size_t(view)].kernel; }
  double trainingNegativeLogLikelihood() const { return trainedNll_; }

  // The latent point for a (partial) observation of view `view`, in the caller's units.
  // values: in, D_v entries (ignored where !given); given: in, D_v flags, at least one true.
  Eigen::VectorXd latentFor(int view, const Eigen::VectorXd& values,
                            const std::vector<bool>& given) const;
  // The GP mean of view `view` at latent point x, in the caller's units (D_v).
  Eigen::VectorXd meanAt(int view, const Eigen::VectorXd& x) const;
  // Both steps: view `to` predicted from an observation of view `from`.
  Eigen::VectorXd predict(int from, const Eigen::VectorXd& values, const std::vector<bool>& given,
                          int to) const;

  // For tests (finite-difference checks). The packed parameters are [vec(X) column-major;
  // 4 log kernel parameters per view]; the view data are this model's (scaled) training data.
  Eigen::VectorXd packedParameters() const;
  double negativeLogLikelihood(const Eigen::VectorXd& packed, Eigen::VectorXd* gradient) const;
  double latentObjective(int view, const Eigen::VectorXd& scaledValues,
                         const std::vector<int>& givenColumns, const Eigen::VectorXd& x,
                         Eigen::VectorXd* gradient) const;
  // values in the caller's units -> the model's scaled units of that view.
  Eigen::VectorXd scaled(int view, const Eigen::VectorXd& values) const;

private:
  struct View {
    Eigen::MatrixXd y; // n x D, centred and scaled
    Eigen::VectorXd offset, scale;
    RbfBiasWhiteKernel kernel;
    // After training: K^-1 and K^-1 Y, for predictions.
    Eigen::MatrixXd inverse, weights;
  };
  void prepare(View& view) const;

  std::vector<View> views_;
  Eigen::MatrixXd latents_;
  SharedGplvmOptions options_;
  double trainedNll_ = 0.0;
};

} // namespace mensura::eval
