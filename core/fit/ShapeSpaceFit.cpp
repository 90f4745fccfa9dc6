#include "core/fit/ShapeSpaceFit.h"

#include "core/common/MixedPrecision.h"
#include "core/measure/EnclosedVolume.h"
#include "core/model/ScaledBasis.h"

#include <Eigen/Cholesky>

#include <stdexcept>
#include <vector>

namespace mensura {

namespace {
void checkVertices(const MeasurementEnergy& energy, const ShapeSpace& space) {
  for (const int v : energy.vertices())
    if (3 * Eigen::Index(v) + 2 >= space.mean.size())
      throw std::invalid_argument("ShapeSpaceFit: a segment vertex is outside the shape space");
}
} // namespace

ShapeSpaceFit::ShapeSpaceFit(const ShapeSpace& space, const MeasurementEnergy& energy)
    : energy_(energy) {
  checkVertices(energy, space);
  const Eigen::Index k = space.basis.cols();
  const Eigen::Index t = energy.vertexCount();
  const std::vector<int>& vertices = energy.vertices();
  rows_.resize(3 * t, k);
  mean_.resize(3 * t);
  for (Eigen::Index i = 0; i < t; ++i)
    mean_.segment<3>(3 * i) = space.mean.segment<3>(3 * vertices[std::size_t(i)]);
  for (Eigen::Index j = 0; j < k; ++j) // column by column: the basis is column-major
    for (Eigen::Index i = 0; i < t; ++i)
      rows_.col(j).segment<3>(3 * i) =
          (space.basis.col(j).segment<3>(3 * vertices[std::size_t(i)]) * space.sd(j))
              .cast<float>();
}

ShapeSpaceFit::ShapeSpaceFit(const ShapeSpace& space, const ScaledBasis& scaled,
                             const MeasurementEnergy& energy, const MassEnergy& mass,
                             const Eigen::VectorXd& at)
    : ShapeSpaceFit(space, scaled, energy) {
  if (at.size() != scaled.cols())
    throw std::invalid_argument("ShapeSpaceFit: the mass's weights do not fit the shape space");
  mass_ = &mass;
  massAt_ = at;
  const Vertices mesh = shapeFromNormalised(space, scaled, at);
  Vertices dv;
  volumeAt_ = enclosedVolumeGradient(mass.faces(), mesh, dv);
  volumeSlope_.resize(scaled.cols());
  multiplyTransposed(scaled.data(), scaled.rows(), scaled.cols(), dv.data(), volumeSlope_.data());
}

ShapeSpaceFit::ShapeSpaceFit(const ShapeSpace& space, const ScaledBasis& scaled,
                             const MeasurementEnergy& energy)
    : energy_(energy) {
  checkVertices(energy, space);
  if (scaled.rows() != space.mean.size() || scaled.cols() != space.sd.size())
    throw std::invalid_argument("ShapeSpaceFit: the scaled basis does not fit the shape space");
  const Eigen::Index t = energy.vertexCount();
  const std::vector<int>& vertices = energy.vertices();
  rows_.resize(3 * t, scaled.cols());
  mean_.resize(3 * t);
  for (Eigen::Index i = 0; i < t; ++i) {
    const Eigen::Index v = vertices[std::size_t(i)];
    mean_.segment<3>(3 * i) = space.mean.segment<3>(3 * v);
    rows_.middleRows<3>(3 * i) = scaled.middleRows<3>(3 * v);
  }
}

Vertices ShapeSpaceFit::positions(const Eigen::VectorXd& z) const {
  Vertices p(energy_.vertexCount(), 3);
  multiplyRows(rows_.data(), rows_.rows(), rows_.cols(), z.data(), p.data());
  asShapeVector(p) += mean_;
  return p;
}

double ShapeSpaceFit::evaluate(const Eigen::VectorXd& z, Eigen::VectorXd* gradient,
                               Vertices& touched) const {
  touched = positions(z);
  Vertices g;
  double e = gradient ? energy_.value(touched, g) : energy_.value(touched);
  if (gradient) {
    gradient->resize(rows_.cols());
    multiplyTransposed(rows_.data(), rows_.rows(), rows_.cols(), g.data(), gradient->data());
  }
  if (mass_) {
    Eigen::VectorXd dr;
    const double r = massResidual(z, gradient ? &dr : nullptr);
    e += r * r;
    if (gradient) *gradient += 2.0 * r * dr;
  }
  return e;
}

double ShapeSpaceFit::massResidual(const Eigen::VectorXd& z, Eigen::VectorXd* gradient) const {
  double drdv = 0.0;
  const double r = mass_->residualOfVolume(volumeAt_ + volumeSlope_.dot(z - massAt_), &drdv);
  if (gradient) *gradient = drdv * volumeSlope_;
  return r;
}

double ShapeSpaceFit::energy(const Eigen::VectorXd& z) const {
  Vertices touched;
  return evaluate(z, nullptr, touched);
}

double ShapeSpaceFit::energy(const Eigen::VectorXd& z, Eigen::VectorXd& gradient) const {
  Vertices touched;
  return evaluate(z, &gradient, touched);
}

Eigen::MatrixXd ShapeSpaceFit::curvature(const Eigen::VectorXd& z, double relativeDamping) const {
  std::vector<MeasurementEnergy::Residual> residuals;
  energy_.residuals(positions(z), residuals);
  // Row e of J = dr_e/dz: sum over the term's vertices of weight[k] * dr/dd . (their 3 rows).
  const std::vector<MeasurementEnergy::Term>& terms = energy_.terms();
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(Eigen::Index(terms.size()), rows_.cols());
  Eigen::RowVectorXd row(rows_.cols());
  for (std::size_t e = 0; e < terms.size(); ++e) {
    row.setZero();
    for (int k = 0; k < 4; ++k) {
      const double w = terms[e].weight[std::size_t(k)];
      if (w == 0.0) continue;
      const Eigen::Index v = terms[e].vertex[std::size_t(k)];
      row.noalias() +=
          (w * residuals[e].dd.transpose()) * rows_.middleRows<3>(3 * v).cast<double>();
    }
    j.row(Eigen::Index(e)) = row;
  }
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(rows_.cols(), rows_.cols());
  // No segments (a weight alone): Eigen's product blocking divides by the empty depth.
  if (j.rows() > 0) h.selfadjointView<Eigen::Lower>().rankUpdate(j.transpose(), 2.0);
  if (mass_) { // its one dense row dr/dz
    Eigen::VectorXd rowMass;
    massResidual(z, &rowMass);
    h.selfadjointView<Eigen::Lower>().rankUpdate(rowMass, 2.0);
  }
  const double largest = h.diagonal().maxCoeff();
  h.diagonal().array() += largest > 0.0 ? relativeDamping * largest : 1.0;
  return h.selfadjointView<Eigen::Lower>();
}

MinimiserReport ShapeSpaceFit::minimise(Eigen::VectorXd& z, const TerminationCriteria& criteria,
                                        double bound, const IterationObserver& observer) const {
  if (energy_.empty() && !mass_) return {0, 0.0};
  if (!(bound > 0.0)) throw std::invalid_argument("ShapeSpaceFit: the bound must be positive");
  const auto clamp = [bound](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    return v.cwiseMax(-bound).cwiseMin(bound);
  };
  z = clamp(z);
  const Eigen::MatrixXd h = curvature(z, kPreconditionerDamping);
  std::vector<bool> fixed(std::size_t(z.size()), false);
  MinimiserReport total{0, energy(z)};
  for (;;) {
    std::vector<Eigen::Index> free;
    for (Eigen::Index i = 0; i < z.size(); ++i)
      if (!fixed[std::size_t(i)]) free.push_back(i);
    const Eigen::Index n = Eigen::Index(free.size());
    TerminationCriteria remaining = criteria;
    remaining.maxIterations = criteria.maxIterations - total.iterations;
    if (n == 0 || remaining.maxIterations <= 0) break;
    Eigen::MatrixXd hf(n, n);
    for (Eigen::Index a = 0; a < n; ++a)
      for (Eigen::Index b = 0; b < n; ++b)
        hf(a, b) = h(free[std::size_t(a)], free[std::size_t(b)]);
    // z_F = z0_F + U^-1 y with U^T U = H_FF, so dE/dy = U^-T dE/dz_F.
    const Eigen::LLT<Eigen::MatrixXd> llt(hf);
    if (llt.info() != Eigen::Success)
      throw std::runtime_error("ShapeSpaceFit: the preconditioner is not positive definite");
    const Eigen::VectorXd z0 = z;
    const auto unclamped = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd {
      const Eigen::VectorXd step = llt.matrixU().solve(y);
      Eigen::VectorXd w = z0;
      for (Eigen::Index a = 0; a < n; ++a)
        w(free[std::size_t(a)]) += step(a);
      return w;
    };
    // The lengths at the last point evaluated, which the line search ends on: the accepted one.
    const bool testLengths = criteria.lengthTolerance > 0.0 || criteria.misfitShare > 0.0;
    Eigen::VectorXd evaluated, accepted = testLengths ? energy_.lengths(positions(z0))
                                                      : Eigen::VectorXd();
    double evaluatedEnergy = 0.0, acceptedEnergy = energy(z0);
    Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
    const MinimiserReport report = minimiseLbfgs(
        [&](const Eigen::VectorXd& at, Eigen::VectorXd& g) {
          const Eigen::VectorXd w = unclamped(at);
          Vertices p;
          Eigen::VectorXd gz;
          const double e = evaluate(clamp(w), &gz, p);
          if (testLengths) evaluated = energy_.lengths(p);
          evaluatedEnergy = e;
          Eigen::VectorXd gf(n);
          for (Eigen::Index a = 0; a < n; ++a) { // zero along components past their bound
            const Eigen::Index i = free[std::size_t(a)];
            gf(a) = std::abs(w(i)) > bound ? 0.0 : gz(i);
          }
          g = llt.matrixL().solve(gf);
          return e;
        },
        y, remaining,
        observer ? IterationObserver([&](int iteration, const Eigen::VectorXd& at, double e) {
          observer(total.iterations + iteration, clamp(unclamped(at)), e);
        })
                 : IterationObserver{},
        testLengths ? ConvergenceTest([&](const Eigen::VectorXd&) {
          const bool settled =
              energy_.lengthsSettled(accepted, evaluated, acceptedEnergy, evaluatedEnergy,
                                     criteria.lengthTolerance, criteria.misfitShare);
          accepted = evaluated;
          acceptedEnergy = evaluatedEnergy;
          return settled;
        })
                    : ConvergenceTest{});
    total.iterations += report.iterations;
    total.energy = report.energy;
    z = clamp(unclamped(y));
    // Components held at their bound by a gradient pointing out of the box: fix them there.
    Eigen::VectorXd g;
    energy(z, g);
    bool more = false;
    for (const Eigen::Index i : free)
      if (std::abs(z(i)) >= bound && g(i) * z(i) < 0.0) {
        fixed[std::size_t(i)] = true;
        more = true;
      }
    if (!more) break;
  }
  return total;
}

} // namespace mensura
