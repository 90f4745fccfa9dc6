#include "core/fit/ShapeSpaceFit.h"

#include <stdexcept>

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

MinimiserReport ShapeSpaceFit::minimise(Eigen::VectorXd& z, const TerminationCriteria& criteria,
                                        const IterationObserver& observer) const {
  if (energy_.empty()) return {0, 0.0};
  return minimiseLbfgs(
      [this](const Eigen::VectorXd& x, Eigen::VectorXd& g) { return energy(x, g); }, z, criteria,
      observer);
}

} // namespace mensura
