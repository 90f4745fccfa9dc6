#pragma once
// Stage 1 (paper §4.1) at one linearisation: E_m as a function of the normalised PCA weights
// z = W / sd, X = mean + A diag(sd) z. Only the rows of A for the vertices the measurement
// segments touch are gathered (3T x k instead of 3m x k), so an evaluation costs O(T k) however
// fine the mesh. The gradient is the chain rule through those rows: dE/dz = (A_T diag(sd))^T
// dE/dP_T. Optimising z rather than W gives every component the same prior scale, which is
// also the scale of the clamp at +-l.

#include "core/fit/MeasurementEnergy.h"
#include "core/fit/Minimiser.h"
#include "core/model/Model.h"

#include <Eigen/Core>

namespace mensura {

class ShapeSpaceFit {
public:
  // space, energy: in, must outlive this object.
  ShapeSpaceFit(const ShapeSpace& space, const MeasurementEnergy& energy);

  double energy(const Eigen::VectorXd& z) const;
  double energy(const Eigen::VectorXd& z, Eigen::VectorXd& gradient) const;
  // The touched vertices' positions (compact order of the energy) at z.
  Vertices positions(const Eigen::VectorXd& z) const;

  // Minimises E_m over z from z (in: start, out: result) with L-BFGS, by `criteria`.
  // Preconditioned: the measurements' curvatures differ by many orders of magnitude (a
  // stature's residual is ~L^2, a circumference's hundreds of segments ~(L/N)^2 each), so plain
  // L-BFGS crawled to its iteration cap. It runs in y, z = z0 + U^-1 y with U^T U =
  // curvature(z0): the same minimiser, Gauss-Newton-like steps. The gradient test of
  // `criteria` applies to dE/dy, the gradient in the variables optimised.
  MinimiserReport minimise(Eigen::VectorXd& z, const TerminationCriteria& criteria,
                           const IterationObserver& observer = {}) const;

  // Gauss-Newton curvature of E_m at z, 2 J^T J with J = dr/dz over the terms' residuals,
  // plus relativeDamping times its largest diagonal entry on the diagonal (positive definite
  // when some measurements leave components undetermined). The damping also keeps the steps
  // in weakly determined directions short: 1e-9 let z wander past the clamp at l (MakeHuman
  // held-out errors 10x those of 1e-5), 1e-4 converged more slowly.
  Eigen::MatrixXd curvature(const Eigen::VectorXd& z, double relativeDamping) const;
  static constexpr double kPreconditionerDamping = 1e-5;

private:
  const MeasurementEnergy& energy_;
  Eigen::MatrixXd rows_; // 3T x k: rows of A diag(sd) at the touched vertices, x y z per vertex
  Eigen::VectorXd mean_; // 3T
};

} // namespace mensura
