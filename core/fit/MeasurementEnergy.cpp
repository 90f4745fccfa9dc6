#include "core/fit/MeasurementEnergy.h"

#include <algorithm>
#include <stdexcept>

namespace mensura {

MeasurementEnergy::MeasurementEnergy(const std::vector<Linearisation>& linearisations,
                                     const std::vector<double>& targets, const Vertices& at) {
  if (linearisations.size() != targets.size())
    throw std::invalid_argument("MeasurementEnergy: one target per linearisation expected");
  for (const Linearisation& lin : linearisations)
    for (const Segment& s : lin.segments)
      vertices_.insert(vertices_.end(), {s.from.a, s.from.b, s.to.a, s.to.b});
  std::sort(vertices_.begin(), vertices_.end());
  vertices_.erase(std::unique(vertices_.begin(), vertices_.end()), vertices_.end());
  const auto compact = [&](int v) {
    return static_cast<int>(std::lower_bound(vertices_.begin(), vertices_.end(), v) -
                            vertices_.begin());
  };

  for (std::size_t m = 0; m < linearisations.size(); ++m) {
    const Linearisation& lin = linearisations[m];
    double total = 0.0;
    for (const Segment& s : lin.segments)
      total += lin.segmentLength(s, at);
    if (!(total > 0.0)) continue;
    const double ratio = targets[m] / total; // l_t / l_g
    for (const Segment& s : lin.segments) {
      Term t;
      t.vertex = {compact(s.from.a), compact(s.from.b), compact(s.to.a), compact(s.to.b)};
      t.weight = {-(1.0 - s.from.t), -s.from.t, 1.0 - s.to.t, s.to.t};
      const double target = ratio * lin.segmentLength(s, at);
      t.targetSquared = target * target;
      if (lin.axis) {
        t.alongAxis = true;
        t.axis = *lin.axis;
      }
      t.measurement = static_cast<int>(m);
      terms_.push_back(t);
    }
  }
}

Vertices MeasurementEnergy::gather(const Vertices& mesh) const {
  Vertices out(vertexCount(), 3);
  for (int i = 0; i < vertexCount(); ++i)
    out.row(i) = mesh.row(vertices_[std::size_t(i)]);
  return out;
}

void MeasurementEnergy::scatterAdd(const Vertices& compact, Vertices& mesh) const {
  for (int i = 0; i < vertexCount(); ++i)
    mesh.row(vertices_[std::size_t(i)]) += compact.row(i);
}

namespace {
// r = |d|^2 - t^2 (or (axis . d)^2 - t^2) and dr/dd.
MeasurementEnergy::Residual residualOf(const MeasurementEnergy::Term& t, const Eigen::Vector3d& d) {
  MeasurementEnergy::Residual r;
  if (t.alongAxis) {
    const double along = t.axis.dot(d);
    r.value = along * along - t.targetSquared;
    r.dd = 2.0 * along * t.axis;
  } else {
    r.value = d.squaredNorm() - t.targetSquared;
    r.dd = 2.0 * d;
  }
  return r;
}
} // namespace

double MeasurementEnergy::value(const Vertices& positions) const {
  double e = 0.0;
  for (const Term& t : terms_) {
    const double r = residualOf(t, difference(t, positions)).value;
    e += r * r;
  }
  return e;
}

double MeasurementEnergy::value(const Vertices& positions, Vertices& gradient) const {
  gradient.setZero(positions.rows(), 3);
  double e = 0.0;
  for (const Term& t : terms_) {
    const Residual r = residualOf(t, difference(t, positions));
    e += r.value * r.value;
    const Eigen::RowVector3d g = 2.0 * r.value * r.dd.transpose(); // d(r^2)/dd
    for (int k = 0; k < 4; ++k)
      gradient.row(t.vertex[std::size_t(k)]) += t.weight[std::size_t(k)] * g;
  }
  return e;
}

double MeasurementEnergy::negligibleValue(double relativeLengthError) const {
  double e = 0.0;
  for (const Term& t : terms_) {
    const double r = 2.0 * relativeLengthError * t.targetSquared;
    e += r * r;
  }
  return e;
}

void MeasurementEnergy::residuals(const Vertices& positions, std::vector<Residual>& out) const {
  out.resize(terms_.size());
  for (std::size_t i = 0; i < terms_.size(); ++i)
    out[i] = residualOf(terms_[i], difference(terms_[i], positions));
}

} // namespace mensura
