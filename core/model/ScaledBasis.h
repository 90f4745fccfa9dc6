#pragma once
// The PCA basis in the form predictions read it: A diag(sd), so that X = mean + B z for the
// normalised weights z = W / sd; row-major, so that the x, y and z rows of a vertex are
// contiguous (stage 1 gathers the touched vertices' rows as one copy of 3 k values each, where
// the column-major basis takes 3 k scattered reads per vertex, ~35 ms at 60k triangles); and
// stored in float, because every reconstruction streams the whole matrix from memory (143 MB
// in double at 60k triangles and 199 components: 10-12 ms, against 6 ms in float). Products
// accumulate in double; the float rounding moves a shape by ~1e-6 of its displacement from
// the mean (1e-5 mm). Made once per model by the Predictor.

#include "core/model/Model.h"

#include <Eigen/Core>

namespace mensura {

using ScaledBasis = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// space: in. Returns A diag(sd), 3m x k.
ScaledBasis scaledBasis(const ShapeSpace& space);

// mean + B z as vertices. z: in, k normalised weights.
Vertices shapeFromNormalised(const ShapeSpace& space, const ScaledBasis& basis,
                             const Eigen::VectorXd& z);

// The normalised weights of the shape's projection onto the space, (B^T (X - mean)) / sd^2
// (= weightsOfShape / sd). vertices: in, m x 3.
Eigen::VectorXd normalisedOfShape(const ShapeSpace& space, const ScaledBasis& basis,
                                  const Vertices& vertices);

} // namespace mensura
