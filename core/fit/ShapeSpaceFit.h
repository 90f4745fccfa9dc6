#pragma once
// Stage 1 (paper §4.1) at one linearisation: E_m as a function of the normalised PCA weights
// z = W / sd, X = mean + A diag(sd) z. Only the rows of A for the vertices the measurement
// segments touch are gathered (3T x k instead of 3m x k), so an evaluation costs O(T k) however
// fine the mesh. The gradient is the chain rule through those rows: dE/dz = (A_T diag(sd))^T
// dE/dP_T. Optimising z rather than W gives every component the same prior scale, which is
// also the scale of the clamp at +-l.

#include "core/fit/MassEnergy.h"
#include "core/fit/MeasurementEnergy.h"
#include "core/fit/Minimiser.h"
#include "core/model/Model.h"
#include "core/model/ScaledBasis.h"

#include <Eigen/Core>
#include <limits>

namespace mensura {

class ShapeSpaceFit {
public:
  // space, energy: in, must outlive this object. scaled: in, scaledBasis(space), read here
  // only; the form without it gathers from the column-major basis (slower, for one-off use
  // and tests). Either way the rows are kept in float.
  ShapeSpaceFit(const ShapeSpace& space, const MeasurementEnergy& energy);
  ShapeSpaceFit(const ShapeSpace& space, const ScaledBasis& scaled,
                const MeasurementEnergy& energy);
  // With a body-mass target added to E_m (mass: in, must outlive this object), its volume
  // linearised at the weights `at` as the segments are: V(z) = V(at) + (B^T dV/dX)(z - at).
  // The exact volume would rebuild the whole mesh at every evaluation (a stage 1 of 250
  // iterations took 1.1 s instead of 0.1 s); linear, an evaluation costs O(k), and the
  // relinearisations and stage 2 take up the cubic rest.
  ShapeSpaceFit(const ShapeSpace& space, const ScaledBasis& scaled,
                const MeasurementEnergy& energy, const MassEnergy& mass,
                const Eigen::VectorXd& at);

  double energy(const Eigen::VectorXd& z) const;
  double energy(const Eigen::VectorXd& z, Eigen::VectorXd& gradient) const;
  // The touched vertices' positions (compact order of the energy) at z.
  Vertices positions(const Eigen::VectorXd& z) const;

  // Minimises E_m over z from z (in: start, out: result) with L-BFGS, by `criteria`, within
  // the box |z_i| <= bound (paper §3.3's restriction to l standard deviations; infinity for
  // none). The start is clamped into the box first.
  //
  // Preconditioned: the measurements' curvatures differ by many orders of magnitude (a
  // stature's residual is ~L^2, a circumference's hundreds of segments ~(L/N)^2 each), so plain
  // L-BFGS crawls to its iteration cap. It runs in y, z_F = z0_F + U^-1 y with U^T U the
  // Gauss-Newton curvature at the start restricted to the free components F: the same
  // minimiser, Gauss-Newton-like steps. The gradient test of `criteria` applies to dE/dy.
  //
  // The box: the energy minimised is E_m(clamp(z)) (its gradient is zero along components
  // past their bound), so every iterate's clamped shape is no worse than the start. When a
  // run ends with components held at their bound by a gradient pointing out of the box, those
  // are fixed there and the rest minimised again (an active set; the iteration cap is shared).
  // Clamping only after an unconstrained minimisation, as the paper does, let z wander far
  // past l along weakly determined directions and the clamp then undid stage 1's work.
  MinimiserReport minimise(Eigen::VectorXd& z, const TerminationCriteria& criteria,
                           double bound = std::numeric_limits<double>::infinity(),
                           const IterationObserver& observer = {}) const;

  // Gauss-Newton curvature of E_m at z, 2 J^T J with J = dr/dz over the terms' residuals,
  // plus relativeDamping times its largest diagonal entry on the diagonal (positive definite
  // when some measurements leave components undetermined).
  Eigen::MatrixXd curvature(const Eigen::VectorXd& z, double relativeDamping) const;
  // Just enough to make the curvature safely positive definite. Larger dampings were tried as
  // a way to keep z from wandering (1e-5 before the box): they bury the circumferences'
  // curvature, 1e-6 of a stature's, and L-BFGS crawled to its cap with 30 measurements (300
  // iterations, 230 ms at 60k triangles, against 42 iterations at 1e-11).
  static constexpr double kPreconditionerDamping = 1e-11;

private:
  // E_m plus the mass term at z and, when `gradient` is not null, its gradient in z.
  // touched: out, the touched vertices' positions, for the length test.
  double evaluate(const Eigen::VectorXd& z, Eigen::VectorXd* gradient, Vertices& touched) const;
  // The mass term's residual at z and dr/dz (k).
  double massResidual(const Eigen::VectorXd& z, Eigen::VectorXd* gradient) const;

  const MeasurementEnergy& energy_;
  const MassEnergy* mass_ = nullptr;
  double volumeAt_ = 0.0;        // V at massAt_
  Eigen::VectorXd massAt_;       // the weights the volume is linearised at
  Eigen::VectorXd volumeSlope_;  // dV/dz there
  // 3T x k: rows of A diag(sd) at the touched vertices, x y z per vertex; float as the
  // ScaledBasis is (products accumulate in double, core/common/MixedPrecision.h)
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows_;
  Eigen::VectorXd mean_; // 3T
};

} // namespace mensura
