#pragma once
// The feature-analysis shape mean + B clamp(C [P; 1], l) (B = A diag(sd), the ScaledBasis; C
// the feature-analysis coefficients) without streaming B. Up to the clamp, feature analysis is
// one linear map from the measurements to the vertices, so it is composed once per model:
//   D = B C_P (3m x M, C_P the measurement columns of C), x0 = mean + B (C_P Pbar + c),
//   X = x0 + D (P - Pbar) + sum over the clamped components j of B_j (clamp(z_j) - z_j).
// D has M columns (30) where B has k (199 for 200 subjects): at 60k triangles a shape reads
// 11 MB instead of 72 MB; composing costs 50-90 ms once per model there (the built-in body,
// k = 114, M = 31). Pbar (the training mean) keeps the float products small. A clamped
// component adds one float of each row of B, up to a cache line per row; once more than k/16
// are clamped (two sliders at opposite ends of their ranges clamp 37 of the built-in model's
// 115), that could read more than the whole of B, and the full product mean + B z is used.

#include "core/model/Model.h"
#include "core/model/ScaledBasis.h"

#include <Eigen/Core>

namespace mensura {

class FeatureAnalysisShape {
public:
  // model: in; basis: in, scaledBasis(model.shapeSpace). Throws std::invalid_argument when the
  // basis, the feature analysis or the measurement statistics do not fit the model.
  FeatureAnalysisShape(const Model& model, const ScaledBasis& basis);

  // The shape for normalised weights clamped = clampWeights(unclamped, l), unclamped =
  // normalisedWeights(fa, measurements).
  // basis:        in, the one given to the constructor
  // measurements: in, M, the full measurement vector P (mm)
  // unclamped:    in, k, C [P; 1]
  // clamped:      in, k, the weights the shape has
  Vertices shape(const ScaledBasis& basis, const Eigen::VectorXd& measurements,
                 const Eigen::VectorXd& unclamped, const Eigen::VectorXd& clamped) const;

private:
  Eigen::VectorXd mean_;    // 3m, of the shape space
  Eigen::VectorXd origin_;  // x0, 3m
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> composed_; // D, 3m x M
  Eigen::VectorXd measurementMean_; // Pbar, M
};

} // namespace mensura
