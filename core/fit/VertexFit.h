#pragma once
// Stage 2 (paper §4.2) at one linearisation: minimise E = (1 - lambda) E_m + lambda E_s over
// the vertex positions X, with E_s over the displacements X - reference from the stage-1
// shape. Two solvers:
//
// L-BFGS, the paper's reference: LBFGS++ over all 3m coordinates.
//
// Gauss-Newton: with residuals r_e of the segments and their Jacobian J, each step solves
//   H delta = -grad E,   H = 2 (1 - lambda) J^T J + lambda (4 L + shift I)
// by preconditioned conjugate gradients, then backtracks on E until it decreases. The
// preconditioner combines two solves (a balancing, two-level Schwarz preconditioner,
// symmetric positive definite by construction):
//   - global: lambda F with F = 4 L + shift I, the smoothness part, fixed by the topology and
//     factorised once per model (SmoothnessSolver; its factor in float, F^-1 to ~1 %);
//   - local: H restricted to the T vertices the segments touch (3T unknowns, all of J^T J
//     and the smoothness couplings among them), factorised once per Gauss-Newton step.
//   M^-1 r = B r + (I - B H) lambda^-1 F^-1 (I - H B) r,  B = the local solve padded with 0.
// The measurement rows are stiff but touch few vertices; the smoothness is global but soft:
// each part is solved where it lives, and a handful of CG iterations converge a step.

#include "core/common/Cancellation.h"
#include "core/fit/MassEnergy.h"
#include "core/fit/MeasurementEnergy.h"
#include "core/fit/Minimiser.h"
#include "core/fit/SmoothnessEnergy.h"
#include "core/fit/SmoothnessSolver.h"
#include "core/mesh/MeshTopology.h"

namespace mensura {

struct GaussNewtonSettings {
  int maxCgIterations = 20;          // per step
  double cgTolerance = 1e-2;         // relative, in the preconditioner's norm
  int maxLineSearchHalvings = 30;
};

class VertexFit {
public:
  // topology, smoothness, solver, energy, reference: in, must outlive this object; solver
  // may be null when only minimiseLbfgs() is used. lambda: in, [0, 1). mass: in, optional, a
  // body-mass target weighed as E_m is; its Gauss-Newton term is one dense rank-one update of
  // H, applied matrix-free (CG absorbs it in an iteration or two) and left out of the local
  // solve, which would otherwise span the whole mesh.
  VertexFit(const MeshTopology& topology, const SmoothnessEnergy& smoothness,
            const SmoothnessSolver* solver, const MeasurementEnergy& energy,
            const Vertices& reference, double lambda, const MassEnergy* mass = nullptr);

  double energy(const Vertices& x) const;
  double energy(const Vertices& x, Vertices& gradient) const;

  // Both minimise from x (in: start, out: result), by `criteria`, calling `observer` after each
  // iteration with the flattened positions; cancel is polled within Gauss-Newton steps too.
  MinimiserReport minimiseLbfgs(Vertices& x, const TerminationCriteria& criteria,
                                const IterationObserver& observer = {}) const;
  MinimiserReport minimiseGaussNewton(Vertices& x, const TerminationCriteria& criteria,
                                      const IterationObserver& observer = {},
                                      const CancellationToken& cancel = {},
                                      const GaussNewtonSettings& settings = {}) const;

private:
  class Step;
  const MeshTopology& topology_;
  const SmoothnessEnergy& smoothness_;
  const SmoothnessSolver* solver_;
  const MeasurementEnergy& energy_;
  const Vertices& reference_;
  double lambda_;
  const MassEnergy* mass_;
};

} // namespace mensura
