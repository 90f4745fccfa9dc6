#include "core/fit/VertexFit.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mensura {
namespace {

double dot(const Vertices& a, const Vertices& b) {
  return asShapeVector(a).dot(asShapeVector(b));
}

Eigen::VectorXd flatten(const Vertices& v) {
  return asShapeVector(v);
}

Vertices unflatten(const Eigen::VectorXd& x) {
  Vertices v(x.size() / 3, 3);
  asShapeVector(v) = x;
  return v;
}

} // namespace

VertexFit::VertexFit(const MeshTopology& topology, const SmoothnessEnergy& smoothness,
                     const SmoothnessSolver* solver, const MeasurementEnergy& energy,
                     const Vertices& reference, double lambda, const MassEnergy* mass)
    : topology_(topology), smoothness_(smoothness), solver_(solver), energy_(energy),
      reference_(reference), lambda_(lambda), mass_(mass) {
  if (!(lambda >= 0.0 && lambda < 1.0)) throw std::invalid_argument("lambda must be in [0, 1)");
  if (reference.rows() != smoothness.vertexCount())
    throw std::invalid_argument("VertexFit: the reference shape has the wrong vertex count");
}

double VertexFit::energy(const Vertices& x) const {
  const Vertices d = x - reference_;
  const double em = energy_.value(energy_.gather(x)) + (mass_ ? mass_->value(x) : 0.0);
  return (1.0 - lambda_) * em + lambda_ * smoothness_.value(d);
}

double VertexFit::energy(const Vertices& x, Vertices& gradient) const {
  const Vertices d = x - reference_;
  Vertices compact;
  double em = energy_.value(energy_.gather(x), compact);
  const double es = smoothness_.value(d, gradient);
  gradient *= lambda_;
  energy_.scatterAdd((1.0 - lambda_) * compact, gradient);
  if (mass_) {
    Vertices gm;
    em += mass_->value(x, gm);
    gradient += (1.0 - lambda_) * gm;
  }
  return (1.0 - lambda_) * em + lambda_ * es;
}

MinimiserReport VertexFit::minimiseLbfgs(Vertices& x, const TerminationCriteria& criteria,
                                         const IterationObserver& observer) const {
  Eigen::VectorXd flat = flatten(x);
  // The lengths and energy at the last point evaluated, which the line search ends on.
  Eigen::VectorXd accepted = energy_.lengths(energy_.gather(x));
  double acceptedEnergy = energy(x), evaluatedEnergy = 0.0;
  const MinimiserReport report = mensura::minimiseLbfgs(
      [&](const Eigen::VectorXd& v, Eigen::VectorXd& g) {
        Vertices gradient;
        const double e = energy(unflatten(v), gradient);
        g = flatten(gradient);
        evaluatedEnergy = e;
        return e;
      },
      flat, criteria, observer,
      (criteria.lengthTolerance > 0.0 || criteria.misfitShare > 0.0)
          ? ConvergenceTest([&](const Eigen::VectorXd& v) {
              const Eigen::VectorXd now = energy_.lengths(energy_.gather(unflatten(v)));
              const bool settled =
                  energy_.lengthsSettled(accepted, now, acceptedEnergy, evaluatedEnergy,
                                         criteria.lengthTolerance, criteria.misfitShare);
              accepted = now;
              acceptedEnergy = evaluatedEnergy;
              return settled;
            })
          : ConvergenceTest{});
  x = unflatten(flat);
  return report;
}

// The Gauss-Newton system at one point: applies H, the local solve B and the preconditioner.
class VertexFit::Step {
public:
  // assumeActive: in, per term; floor guards marked are modelled as active although their
  // vertex is above the floor (see minimiseGaussNewton).
  Step(const VertexFit& fit, const Vertices& x, const std::vector<char>& assumeActive)
      : fit_(fit), energy_(fit.energy_) {
    const Vertices positions = energy_.gather(x);
    energy_.residuals(positions, residuals_);
    const auto& terms = energy_.terms();
    for (std::size_t e = 0; e < terms.size(); ++e)
      if (terms[e].guard && assumeActive[e]) residuals_[e].dd = terms[e].guardScale * terms[e].axis;
    if (fit.mass_) fit.mass_->residual(x, &massRow_);
    chooseDamping();
    chooseRegion();
    factoriseLocal();
  }

  // out = H v (full mesh).
  void applyH(const Vertices& v, Vertices& out) const {
    const double lambda = fit_.lambda_;
    fit_.smoothness_.applyLaplacian(v, out);
    out *= 4.0 * lambda;
    out += damping_ * v;
    const std::vector<int>& mesh = energy_.vertices();
    const auto& terms = energy_.terms();
    for (std::size_t e = 0; e < terms.size(); ++e) {
      const MeasurementEnergy::Term& t = terms[e];
      Eigen::Vector3d jv = Eigen::Vector3d::Zero();
      for (int k = 0; k < 4; ++k)
        jv += t.weight[std::size_t(k)] * v.row(mesh[std::size_t(t.vertex[std::size_t(k)])]).transpose();
      const double y = 2.0 * (1.0 - lambda) * residuals_[e].dd.dot(jv);
      for (int k = 0; k < 4; ++k)
        out.row(mesh[std::size_t(t.vertex[std::size_t(k)])]) +=
            (t.weight[std::size_t(k)] * y) * residuals_[e].dd.transpose();
    }
    if (massRow_.rows() > 0) out += (2.0 * (1.0 - lambda) * dot(massRow_, v)) * massRow_;
  }

  // B r: the local system solved on the touched vertices, zero elsewhere.
  void applyLocal(const Vertices& r, Vertices& out) {
    localRhs_.resize(3 * Eigen::Index(region_.size()));
    for (std::size_t i = 0; i < region_.size(); ++i)
      localRhs_.segment<3>(3 * Eigen::Index(i)) = r.row(region_[i]).transpose();
    localSolution_ = local_.solve(localRhs_);
    out.setZero(r.rows(), 3);
    for (std::size_t i = 0; i < region_.size(); ++i)
      out.row(region_[i]) = localSolution_.segment<3>(3 * Eigen::Index(i)).transpose();
  }

  // M^-1 r = B r + (I - B H) lambda^-1 F^-1 (I - H B) r.
  void precondition(const Vertices& r, Vertices& out) {
    applyLocal(r, out);
    if (fit_.lambda_ == 0.0 || fit_.solver_ == nullptr) return;
    applyH(out, hz_);
    hz_ = r - hz_;
    fit_.solver_->solve(hz_, global_);
    global_ /= fit_.lambda_;
    applyH(global_, hz_);
    applyLocal(hz_, correction_);
    out += global_ - correction_;
  }

private:
  // A Levenberg-Marquardt damping that only regularises the directions no energy sees (the
  // translations, and with lambda = 0 every untouched or sliding direction); it changes the
  // steps, not the minimiser. With smoothness it must equal the shift inside F: a larger one
  // would dwarf the smoothest Laplacian modes in H but not in the global solve, and CG would
  // then need ten times the iterations.
  void chooseDamping() {
    double stiffest = 0.0;
    for (const MeasurementEnergy::Residual& r : residuals_)
      stiffest = std::max(stiffest, 2.0 * (1.0 - fit_.lambda_) * r.dd.squaredNorm());
    damping_ = fit_.lambda_ > 0.0 ? fit_.lambda_ * SmoothnessSolver::shift : 1e-9 * stiffest;
  }

  // The local region: the touched vertices, in the energy's compact order.
  void chooseRegion() {
    region_ = energy_.vertices();
    regionIndex_.assign(std::size_t(fit_.topology_.vertexCount()), -1);
    for (std::size_t i = 0; i < region_.size(); ++i)
      regionIndex_[std::size_t(region_[i])] = static_cast<int>(i);
  }

  // H restricted to the local region: the smoothness among its vertices and all of J^T J.
  void factoriseLocal() {
    const double lambda = fit_.lambda_;
    std::vector<Eigen::Triplet<double>> entries;
    for (std::size_t i = 0; i < region_.size(); ++i) {
      const auto ring = fit_.topology_.neighbours(region_[i]);
      const double diagonal = 4.0 * lambda * double(ring.size()) + damping_;
      for (int c = 0; c < 3; ++c)
        entries.emplace_back(int(3 * i) + c, int(3 * i) + c, diagonal);
      for (const int w : ring)
        if (const int j = regionIndex_[std::size_t(w)]; j >= 0)
          for (int c = 0; c < 3; ++c)
            entries.emplace_back(int(3 * i) + c, 3 * j + c, -4.0 * lambda);
    }
    const auto& terms = energy_.terms();
    for (std::size_t e = 0; e < terms.size(); ++e) {
      const MeasurementEnergy::Term& t = terms[e];
      const Eigen::Matrix3d uu =
          2.0 * (1.0 - lambda) * residuals_[e].dd * residuals_[e].dd.transpose();
      for (int k = 0; k < 4; ++k)
        for (int l = 0; l < 4; ++l) {
          const double w = t.weight[std::size_t(k)] * t.weight[std::size_t(l)];
          if (w == 0.0) continue;
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
              entries.emplace_back(3 * t.vertex[std::size_t(k)] + a,
                                   3 * t.vertex[std::size_t(l)] + b, w * uu(a, b));
        }
    }
    const int n = 3 * static_cast<int>(region_.size());
    Eigen::SparseMatrix<double> h(n, n);
    h.setFromTriplets(entries.begin(), entries.end());
    local_.compute(h);
    if (local_.info() != Eigen::Success)
      throw std::runtime_error("the local Gauss-Newton system could not be factorised");
  }

  const VertexFit& fit_;
  const MeasurementEnergy& energy_;
  std::vector<MeasurementEnergy::Residual> residuals_;
  Vertices massRow_; // dr/dX of the mass term over the whole mesh, or empty
  double damping_ = 0.0;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> local_;
  std::vector<int> region_;      // mesh vertices of the local solve
  std::vector<int> regionIndex_; // mesh vertex -> position in region_, or -1
  Eigen::VectorXd localRhs_, localSolution_;
  Vertices hz_, global_, correction_; // scratch of precondition()
};

MinimiserReport VertexFit::minimiseGaussNewton(Vertices& x, const TerminationCriteria& criteria,
                                               const IterationObserver& observer,
                                               const CancellationToken& cancel,
                                               const GaussNewtonSettings& settings) const {
  if (energy_.empty() && !mass_ && lambda_ == 0.0) return {0, 0.0};
  Vertices gradient;
  double e = energy(x, gradient);
  Termination termination(criteria, e);
  if (termination.stopAtStart(asShapeVector(gradient).norm())) return {0, e};

  MinimiserReport report;
  report.energy = e;
  Eigen::VectorXd lengths = energy_.lengths(energy_.gather(x));
  double previous = e;
  Vertices r, z, p, q, delta, trial;
  const auto& terms = energy_.terms();
  std::vector<char> assumeActive(terms.size(), 0);
  // Preconditioned CG on H delta = -gradient, from delta = 0 or (warm) from the current delta.
  const auto solveStep = [&](Step& step, bool warm) {
    if (warm) {
      step.applyH(delta, q);
      r = -gradient - q;
    } else {
      delta.setZero(x.rows(), 3);
      r = -gradient;
    }
    step.precondition(r, z);
    p = z;
    double rz = dot(r, z);
    // Relative to the right-hand side's own size, so that a warm start needs fewer iterations.
    double rz0 = rz;
    if (warm) {
      Vertices z0;
      step.precondition(gradient, z0);
      rz0 = dot(gradient, z0);
    }
    for (int k = 0; k < settings.maxCgIterations && rz > 0.0; ++k) {
      cancel.throwIfCancelled();
      step.applyH(p, q);
      const double pq = dot(p, q);
      if (!(pq > 0.0)) break;
      const double alpha = rz / pq;
      delta += alpha * p;
      r -= alpha * q;
      step.precondition(r, z);
      const double rzNext = dot(r, z);
      if (rzNext <= settings.cgTolerance * settings.cgTolerance * rz0) break;
      p = z + (rzNext / rz) * p;
      rz = rzNext;
    }
  };
  for (int iteration = 1;; ++iteration) {
    cancel.throwIfCancelled();
    // A floor guard above the floor has neither residual nor curvature, so a step that does
    // not see it may push the sole through the floor, and the line search would then cut it
    // to almost nothing. So the guards such a step would make active are modelled as active
    // and the step solved once more, warm started (an active-set prediction).
    // The set carries over between iterations, so a sole held at the floor stays held, but a
    // guard whose vertex is above the floor while the energy would rather raise it (the sign
    // of its multiplier) is released.
    {
      const Vertices at = energy_.gather(x);
      for (std::size_t e = 0; e < terms.size(); ++e) {
        if (!assumeActive[e]) continue;
        const int v = energy_.vertices()[std::size_t(terms[e].vertex[2])];
        if (terms[e].axis.dot(energy_.difference(terms[e], at)) >= 0.0 &&
            gradient.row(v).dot(terms[e].axis.transpose()) < 0.0)
          assumeActive[e] = 0;
      }
    }
    for (int round = 0;; ++round) {
      Step step(*this, x, assumeActive);
      solveStep(step, round > 0);
      if (round == 1) break;
      bool more = false;
      const Vertices moved = energy_.gather(x + delta);
      for (std::size_t e = 0; e < terms.size(); ++e)
        if (terms[e].guard && !assumeActive[e] &&
            terms[e].axis.dot(energy_.difference(terms[e], moved)) < 0.0) {
          assumeActive[e] = 1;
          more = true;
        }
      if (!more) break;
    }

    // Backtracking (Armijo) on E along delta.
    const double slope = dot(gradient, delta);
    if (!(slope < 0.0)) break; // no descent left: at the minimum up to rounding
    double t = 1.0, eTrial = 0.0;
    bool accepted = false;
    for (int h = 0; h <= settings.maxLineSearchHalvings; ++h, t *= 0.5) {
      trial = x + t * delta;
      eTrial = energy(trial);
      if (std::isfinite(eTrial) && eTrial <= e + 1e-4 * t * slope) {
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
    x = trial;
    e = energy(x, gradient);
    report.iterations = iteration;
    report.energy = e;
    if (observer) observer(iteration, flatten(x), e);
    if (termination.stop(iteration, e, asShapeVector(gradient).norm())) break;
    if (criteria.lengthTolerance > 0.0 || criteria.misfitShare > 0.0) {
      const Eigen::VectorXd now = energy_.lengths(energy_.gather(x));
      const bool settled = energy_.lengthsSettled(lengths, now, previous, e,
                                                  criteria.lengthTolerance, criteria.misfitShare);
      lengths = now;
      previous = e;
      if (settled) break;
    }
  }
  return report;
}

} // namespace mensura
