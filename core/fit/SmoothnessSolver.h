#pragma once
// The smoothness part of the stage-2 Gauss-Newton system, made once per topology and reused
// by every prediction: F = 4 L + shift I (L the uniform graph Laplacian of SmoothnessEnergy,
// so lambda F is the Hessian of lambda E_s plus a tiny shift that makes the translations,
// which no energy sees, solvable). Factorised once with Eigen's SimplicialLDLT (AMD ordering);
// solve() then applies F^-1 to the three coordinate columns in one pass over the factor.
// It is stage 2's conjugate-gradient preconditioner, so the unit factor L is kept in float:
// the passes over it are most of stage 2 and memory-bound (a third fewer bytes, stage 2 ~20 %
// faster at 60k triangles), and L D L^T stays symmetric positive definite for any rounding of
// L, which is all CG needs. The solve is then F^-1 to about 1 % (residual / right-hand side).

#include "core/fit/SmoothnessEnergy.h"

#include <Eigen/Core>
#include <vector>

namespace mensura {

class SmoothnessSolver {
public:
  static constexpr double shift = 1e-6;

  explicit SmoothnessSolver(const SmoothnessEnergy& smoothness);

  int vertexCount() const { return static_cast<int>(inverseDiagonal_.size()); }

  // x ~ F^-1 b (see above), one row per vertex. Thread-safe.
  void solve(const Vertices& b, Vertices& x) const;

private:
  Eigen::VectorXi permutation_;     // row i of b goes to row permutation_[i] of the factor
  std::vector<int> columnStart_;    // the strictly lower unit factor, compressed by column
  std::vector<int> rowIndex_;
  std::vector<float> value_;
  Eigen::VectorXd inverseDiagonal_; // D^-1 of F = P^T L D L^T P
};

} // namespace mensura
