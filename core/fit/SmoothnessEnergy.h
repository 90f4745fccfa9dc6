#pragma once
// The smoothness energy of paper §4.2 over the displacements D = X - X_pca from the stage-1
// shape:
//
//   E_s = sum_i sum_{j in N(i)} |D_i - D_j|^2 = 2 sum_{edges ij} |D_i - D_j|^2 = 2 tr(D^T L D)
//
// N(i) the one-ring, L the uniform graph Laplacian (degree on the diagonal, -1 per edge). The
// double sum counts each edge twice, so the exact gradient is 4 L D; the paper prints half of
// it, which only rescales lambda. Units: mm^2.

#include "core/mesh/MeshTopology.h"
#include "core/mesh/TriangleMesh.h"

#include <Eigen/SparseCore>
#include <array>
#include <vector>

namespace mensura {

class SmoothnessEnergy {
public:
  explicit SmoothnessEnergy(const MeshTopology& topology);

  int vertexCount() const { return vertexCount_; }

  // displacement: in, one row per vertex. gradient: out, dE_s/dD (overwritten).
  double value(const Vertices& displacement) const;
  double value(const Vertices& displacement, Vertices& gradient) const;

  // L D, without forming L: (L D)_i = deg(i) D_i - sum_{j in N(i)} D_j.
  void applyLaplacian(const Vertices& displacement, Vertices& out) const;

  // The uniform graph Laplacian L (vertexCount x vertexCount), E_s = 2 tr(D^T L D).
  Eigen::SparseMatrix<double> laplacian() const;

private:
  int vertexCount_ = 0;
  std::vector<std::array<int, 2>> edges_;
};

} // namespace mensura
