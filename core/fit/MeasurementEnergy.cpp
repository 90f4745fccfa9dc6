#include "core/fit/MeasurementEnergy.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mensura {

MeasurementEnergy::MeasurementEnergy(const std::vector<Linearisation>& linearisations,
                                     const std::vector<double>& targets, const Vertices& at,
                                     EnergyWeighting weighting) {
  if (linearisations.size() != targets.size())
    throw std::invalid_argument("MeasurementEnergy: one target per linearisation expected");
  targets_ = Eigen::Map<const Eigen::VectorXd>(targets.data(), Eigen::Index(targets.size()));
  for (const Linearisation& lin : linearisations)
    for (const Segment& s : lin.segments)
      vertices_.insert(vertices_.end(), {s.from.a, s.from.b, s.to.a, s.to.b});
  for (const Linearisation& lin : linearisations)
    vertices_.insert(vertices_.end(), lin.floorGuard.begin(), lin.floorGuard.end());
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
    // PerMeasurement: r_e ~ 2 l_t(e) (|d_e| - l_t(e)) scaled by l_g / (2 l_t(e) sqrt(sum l_g(e)^2)),
    // so that segments off by one share delta cost (delta l_g)^2 = the error squared in all.
    double squares = 0.0;
    for (const Segment& s : lin.segments)
      squares += std::pow(lin.segmentLength(s, at), 2);
    const auto scaleFor = [&](double target) {
      return weighting == EnergyWeighting::PerMeasurement && target > 0.0 && squares > 0.0
                 ? total / (2.0 * target * std::sqrt(squares))
                 : 1.0;
    };
    for (const Segment& s : lin.segments) {
      Term t;
      t.vertex = {compact(s.from.a), compact(s.from.b), compact(s.to.a), compact(s.to.b)};
      t.weight = {-(1.0 - s.from.t), -s.from.t, 1.0 - s.to.t, s.to.t};
      const double target = ratio * lin.segmentLength(s, at);
      t.targetSquared = target * target;
      t.scale = scaleFor(target);
      if (lin.axis) {
        t.alongAxis = true;
        t.axis = *lin.axis;
      }
      t.measurement = static_cast<int>(m);
      terms_.push_back(t);
    }
    if (!lin.floorGuard.empty() && lin.axis && lin.segments.size() == 1) {
      const int floor = lin.segments.front().from.a;
      for (const int v : lin.floorGuard) {
        Term t;
        t.vertex = {compact(floor), compact(floor), compact(v), compact(v)};
        t.weight = {-1.0, 0.0, 1.0, 0.0};
        t.alongAxis = true;
        t.axis = *lin.axis;
        t.guard = true;
        t.guardScale = 2.0 * targets[m];
        t.scale = weighting == EnergyWeighting::PerMeasurement ? 1.0 / (2.0 * targets[m]) : 1.0;
        t.measurement = static_cast<int>(m);
        terms_.push_back(t);
      }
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
  if (t.guard) {
    const double along = t.axis.dot(d);
    if (along < 0.0) {
      r.value = t.guardScale * along;
      r.dd = t.guardScale * t.axis;
    }
  } else if (t.alongAxis) {
    const double along = t.axis.dot(d);
    r.value = along * along - t.targetSquared;
    r.dd = 2.0 * along * t.axis;
  } else {
    r.value = d.squaredNorm() - t.targetSquared;
    r.dd = 2.0 * d;
  }
  r.value *= t.scale;
  r.dd *= t.scale;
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

Eigen::VectorXd MeasurementEnergy::lengths(const Vertices& positions) const {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(targets_.size());
  for (const Term& t : terms_) {
    if (t.guard) continue;
    const Eigen::Vector3d d = difference(t, positions);
    out(t.measurement) += t.alongAxis ? std::abs(t.axis.dot(d)) : d.norm();
  }
  return out;
}

bool MeasurementEnergy::lengthsSettled(const Eigen::VectorXd& before,
                                       const Eigen::VectorXd& after, double energyBefore,
                                       double energyAfter, double tolerance,
                                       double share) const {
  if (before.size() != targets_.size() || after.size() != targets_.size()) return false;
  if (!(energyBefore - energyAfter <= share * energyBefore)) return false;
  if (targets_.size() == 0) return true;
  const double misfit = (after - targets_).cwiseAbs().maxCoeff();
  return (after - before).cwiseAbs().maxCoeff() < tolerance + share * misfit;
}

double MeasurementEnergy::negligibleValue(double relativeLengthError) const {
  double e = 0.0;
  for (const Term& t : terms_) {
    if (t.guard) continue;
    const double r = 2.0 * relativeLengthError * t.targetSquared * t.scale;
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
