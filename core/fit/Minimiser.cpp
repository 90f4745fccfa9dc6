#include "core/fit/Minimiser.h"

#include "core/common/Cancellation.h"

#include <LBFGS.h>

#include <cmath>
#include <stdexcept>

namespace mensura {

Termination::Termination(const TerminationCriteria& criteria, double initialEnergy)
    : criteria_(criteria), previous_(initialEnergy),
      zero_(!(initialEnergy > criteria.negligibleEnergy)) {
  if (initialEnergy > 0.0 && std::isfinite(initialEnergy)) scale_ = 1.0 / initialEnergy;
}

bool Termination::stopAtStart(double gradientNorm) const {
  return zero_ || criteria_.maxIterations <= 0 ||
         gradientNorm * scale_ < criteria_.gradientTolerance;
}

bool Termination::stop(int iteration, double energy, double gradientNorm) {
  const double change = std::abs(previous_ - energy);
  const bool flat = !(energy > criteria_.negligibleEnergy) ||
                    change <= criteria_.relativeEnergyTolerance * previous_;
  previous_ = energy;
  return flat || gradientNorm * scale_ < criteria_.gradientTolerance ||
         iteration >= criteria_.maxIterations;
}

namespace {

struct Stop {};

// LBFGS++ calls f(x, grad) with the scaled energy; this keeps the best point seen, because a
// failed line search leaves x at its last trial.
struct ScaledProblem {
  const Objective& f;
  const IterationObserver& observer;
  const ConvergenceTest& converged;
  Termination& termination;
  Eigen::VectorXd best;
  double bestEnergy = std::numeric_limits<double>::infinity(); // scaled
  int iterations = 0;

  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) {
    double e = f(x, gradient);
    if (!std::isfinite(e) || !gradient.allFinite()) {
      gradient.setZero();
      return std::numeric_limits<double>::infinity();
    }
    e *= termination.scale();
    gradient *= termination.scale();
    if (e < bestEnergy) {
      bestEnergy = e;
      best = x;
    }
    return e;
  }
  void afterIteration(const Eigen::VectorXd& x, double scaledEnergy,
                      const Eigen::VectorXd& scaledGradient) {
    ++iterations;
    const double energy = scaledEnergy / termination.scale();
    if (observer) observer(iterations, x, energy);
    if (termination.stop(iterations, energy, scaledGradient.norm() / termination.scale()) ||
        (converged && converged(x)))
      throw Stop{};
  }
};

// LBFGS++'s backtracking line search, followed by the per-iteration hook.
template <typename Scalar> class ObservedLineSearch {
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

public:
  template <typename Problem>
  static void LineSearch(Problem& f, Scalar& fx, Vector& x, Vector& grad, Scalar& step,
                         const Vector& drt, const Vector& xp,
                         const LBFGSpp::LBFGSParam<Scalar>& param) {
    LBFGSpp::LineSearchBacktracking<Scalar>::LineSearch(f, fx, x, grad, step, drt, xp, param);
    f.afterIteration(x, fx, grad);
  }
};

} // namespace

MinimiserReport minimiseLbfgs(const Objective& f, Eigen::VectorXd& x,
                              const TerminationCriteria& criteria,
                              const IterationObserver& observer,
                              const ConvergenceTest& converged) {
  Eigen::VectorXd gradient(x.size());
  const double e0 = f(x, gradient);
  if (!std::isfinite(e0)) throw std::runtime_error("the energy is not finite at the start");
  Termination termination(criteria, e0);
  if (termination.stopAtStart(gradient.norm())) return {0, e0};

  LBFGSpp::LBFGSParam<double> param;
  param.m = 8;
  param.epsilon = 0.0; // every test is in afterIteration()
  param.epsilon_rel = 0.0;
  param.past = 0;
  param.max_iterations = 0;
  param.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_WOLFE;
  param.max_linesearch = 40;
  LBFGSpp::LBFGSSolver<double, ObservedLineSearch> solver(param);

  ScaledProblem problem{f, observer, converged, termination, x, 1.0, 0};
  double fx = 0.0;
  try {
    solver.minimize(problem, x, fx);
  } catch (const Stop&) {
  } catch (const Cancelled&) {
    throw;
  } catch (const std::runtime_error&) { // the line search could not make progress
  } catch (const std::logic_error&) {   // not a descent direction (rounding at the optimum)
  }
  x = problem.best;
  return {problem.iterations, problem.bestEnergy / termination.scale()};
}

} // namespace mensura
