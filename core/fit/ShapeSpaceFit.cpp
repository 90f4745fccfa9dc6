#include "core/fit/ShapeSpaceFit.h"

#include <Eigen/Cholesky>
#include <Eigen/SparseCore>

#include <stdexcept>
#include <vector>

namespace mensura {

ShapeSpaceFit::ShapeSpaceFit(const ShapeSpace& space, const MeasurementEnergy& energy)
    : energy_(energy) {
  const Eigen::Index k = space.basis.cols();
  const Eigen::Index t = energy.vertexCount();
  rows_.resize(3 * t, k);
  mean_.resize(3 * t);
  const std::vector<int>& vertices = energy.vertices();
  for (Eigen::Index i = 0; i < t; ++i) {
    const Eigen::Index v = vertices[std::size_t(i)];
    if (3 * v + 2 >= space.mean.size())
      throw std::invalid_argument("ShapeSpaceFit: a segment vertex is outside the shape space");
    mean_.segment<3>(3 * i) = space.mean.segment<3>(3 * v);
  }
  for (Eigen::Index j = 0; j < k; ++j) // column by column: the basis is column-major
    for (Eigen::Index i = 0; i < t; ++i)
      rows_.col(j).segment<3>(3 * i) =
          space.basis.col(j).segment<3>(3 * vertices[std::size_t(i)]) * space.sd(j);
}

Vertices ShapeSpaceFit::positions(const Eigen::VectorXd& z) const {
  Vertices p(energy_.vertexCount(), 3);
  asShapeVector(p).noalias() = mean_;
  asShapeVector(p).noalias() += rows_ * z;
  return p;
}

double ShapeSpaceFit::energy(const Eigen::VectorXd& z) const {
  return energy_.value(positions(z));
}

double ShapeSpaceFit::energy(const Eigen::VectorXd& z, Eigen::VectorXd& gradient) const {
  Vertices g;
  const double e = energy_.value(positions(z), g);
  gradient.noalias() = rows_.transpose() * asShapeVector(g);
  return e;
}

Eigen::MatrixXd ShapeSpaceFit::curvature(const Eigen::VectorXd& z, double relativeDamping) const {
  std::vector<MeasurementEnergy::Residual> residuals;
  energy_.residuals(positions(z), residuals);
  // J = G rows_, G (terms x 3T) sparse: dr_e/dP = weight[k] * dr/dd at the term's vertices.
  const std::vector<MeasurementEnergy::Term>& terms = energy_.terms();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(terms.size() * 12);
  for (std::size_t e = 0; e < terms.size(); ++e)
    for (int k = 0; k < 4; ++k)
      for (int c = 0; c < 3; ++c)
        entries.emplace_back(int(e), 3 * terms[e].vertex[std::size_t(k)] + c,
                             terms[e].weight[std::size_t(k)] * residuals[e].dd(c));
  Eigen::SparseMatrix<double> g(Eigen::Index(terms.size()), rows_.rows());
  g.setFromTriplets(entries.begin(), entries.end()); // sums a vertex's repeated entries
  const Eigen::MatrixXd j = g * rows_;
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(rows_.cols(), rows_.cols());
  h.selfadjointView<Eigen::Lower>().rankUpdate(j.transpose(), 2.0);
  const double largest = h.diagonal().maxCoeff();
  h.diagonal().array() += largest > 0.0 ? relativeDamping * largest : 1.0;
  return h.selfadjointView<Eigen::Lower>();
}

MinimiserReport ShapeSpaceFit::minimise(Eigen::VectorXd& z, const TerminationCriteria& criteria,
                                        const IterationObserver& observer) const {
  if (energy_.empty()) return {0, 0.0};
  // z = z0 + U^-1 y with U^T U the curvature at the start, so dE/dy = U^-T dE/dz.
  const Eigen::LLT<Eigen::MatrixXd> llt(curvature(z, kPreconditionerDamping));
  if (llt.info() != Eigen::Success)
    throw std::runtime_error("ShapeSpaceFit: the preconditioner is not positive definite");
  const Eigen::VectorXd z0 = z;
  const auto weights = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd {
    return z0 + llt.matrixU().solve(y);
  };
  Eigen::VectorXd y = Eigen::VectorXd::Zero(z.size());
  const MinimiserReport report = minimiseLbfgs(
      [&](const Eigen::VectorXd& at, Eigen::VectorXd& g) {
        const double e = energy(weights(at), g);
        g = llt.matrixL().solve(g);
        return e;
      },
      y, criteria,
      observer ? IterationObserver([&](int iteration, const Eigen::VectorXd& at, double e) {
        observer(iteration, weights(at), e);
      })
               : IterationObserver{});
  z = weights(y);
  return report;
}

} // namespace mensura
