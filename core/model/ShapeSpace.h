#pragma once
// The PCA shape space of paper §3.2: X = mean + A W over registered meshes of one topology.
// Built from the n x n Gram matrix of the centred shapes (n subjects << 3m coordinates), so
// the cost is O(n^2 m) time and O(n m) extra memory at most one block of coordinates at a time.

#include "core/common/Cancellation.h"
#include "core/model/Model.h"

#include <Eigen/Core>
#include <vector>

namespace mensura {

struct PrincipalComponents {
  ShapeSpace space;
  Eigen::MatrixXd weights; // n x k: row i = A^T (X_i - mean), the PCA weights of shape i
};

// shapes:        in, n >= 2 vertex blocks with the same row count (not owned; not null)
// varianceShare: in, (0, 1]: keep the fewest leading components whose variances sum to at
//                least this share of the total; 1 keeps every component that carries variance
//                (eigenvalue above 1e-10 of the largest; at most n - 1)
// cancel:        in, polled between blocks of coordinates
// Throws std::invalid_argument for fewer than 2 shapes, differing sizes, a share outside
// (0, 1], or shapes that are all identical (no variance); Cancelled when cancelled.
// Components are ordered by decreasing variance; each basis column has unit length and its
// largest-magnitude entry positive, so the result does not depend on the eigensolver's signs.
PrincipalComponents principalComponents(const std::vector<const Vertices*>& shapes,
                                        double varianceShare = 1.0,
                                        const CancellationToken& cancel = {});

// mean + basis * weights, as vertices. weights: in, k PCA weights (not normalised).
Vertices shapeFromWeights(const ShapeSpace& space, const Eigen::VectorXd& weights);

// basis^T (vertices - mean): the PCA weights of the shape's projection onto the space.
Eigen::VectorXd weightsOfShape(const ShapeSpace& space, const Vertices& vertices);

// The number of leading components whose variances sd_i^2 sum to at least `share` of the total
// (at least 1 when sd is not empty). sd: in, standard deviations, descending; share: in, (0, 1].
// Throws std::invalid_argument for a share outside (0, 1].
int componentsCarrying(const Eigen::VectorXd& sd, double share);

} // namespace mensura
