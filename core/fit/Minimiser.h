#pragma once
// The optimisers' shared parts: the termination criteria of paper §4.3 and L-BFGS (LBFGS++)
// with a hook after every iteration, for progress reports, cancellation and those criteria.
//
// Scaling: the energies are in mm^4 (E_m) and mm^2 (E_s) and start anywhere from 1e-3 to
// 1e12. Each optimisation therefore minimises E(x) / E(x0), which has the same minimiser;
// the relative-change test is unaffected and the gradient test reads |grad E| / E(x0) < tol
// in the units of x (mm in stage 2, standard deviations in stage 1).

#include <Eigen/Core>
#include <functional>
#include <limits>

namespace mensura {

struct TerminationCriteria {
  int maxIterations = 100;
  double gradientTolerance = 1e-8;                      // on the scaled gradient
  double relativeEnergyTolerance = 1e8 * std::numeric_limits<double>::epsilon();
  // Absolute: stop once the energy is at or below this (0: never). An energy that already
  // meets its targets to rounding level must stop, or the relative-change test grinds on the
  // noise of E (seen: 100 Gauss-Newton iterations at E = 1e-21 mm^4); the predictor sets it
  // from MeasurementEnergy::negligibleValue.
  double negligibleEnergy = 0.0;
  // Stop once an iteration moved no measurement's linearised length by more than
  // lengthTolerance (mm) + misfitShare * the largest |length - target| (both 0: off; see
  // MeasurementEnergy::lengthsSettled). Not in the paper: its relative-change test assumes
  // fast final convergence, but with 30 measurements E_m has no zero in the shape space
  // (hundreds of segment targets, ~200 components) and both stages converge linearly onto a
  // positive minimum, trading the lengths against each other by hundredths of a mm while E
  // changes in its fifth digit (stage 1: 100 iterations per linearisation, to its cap). An
  // iteration that moves the lengths by under 1% of their remaining misfit, or 1 um, no
  // longer changes the result. The minimisers apply it through a ConvergenceTest.
  double lengthTolerance = 0.0;
  double misfitShare = 0.0;
};

// Applies the criteria one iteration at a time.
class Termination {
public:
  Termination(const TerminationCriteria& criteria, double initialEnergy);
  // After iteration `iteration` (1-based) reached `energy` with gradient norm `gradientNorm`
  // (both unscaled): true when the optimisation should stop.
  bool stop(int iteration, double energy, double gradientNorm);
  // Before the first iteration: true when the start already satisfies the gradient test or the
  // energy is zero or negligible.
  bool stopAtStart(double gradientNorm) const;
  double scale() const { return scale_; } // 1 / E(x0), or 1 when E(x0) = 0

private:
  TerminationCriteria criteria_;
  double scale_ = 1.0;
  double previous_ = 0.0;
  bool zero_ = false;
};

struct MinimiserReport {
  int iterations = 0;
  double energy = 0.0; // unscaled, at the returned x
};

// f(x, gradient) returns E(x) and writes its gradient (sized like x).
using Objective = std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd& gradient)>;
// Called after each iteration with the iteration number (1-based), the iterate and its energy;
// it may throw (Cancelled) to abandon the optimisation.
using IterationObserver =
    std::function<void(int iteration, const Eigen::VectorXd& x, double energy)>;

// Called after each iteration with the new iterate, after the observer; true ends the
// optimisation there (the lengthTolerance test, which needs the energy's measurements).
using ConvergenceTest = std::function<bool(const Eigen::VectorXd& x)>;

// Minimises f from x (in: the start; out: the best point found) with L-BFGS (memory 8,
// backtracking line search with the Wolfe condition), stopping by `criteria` or `converged`.
// A line search that cannot make progress ends the optimisation at the best point.
// Deterministic.
MinimiserReport minimiseLbfgs(const Objective& f, Eigen::VectorXd& x,
                              const TerminationCriteria& criteria,
                              const IterationObserver& observer = {},
                              const ConvergenceTest& converged = {});

} // namespace mensura
