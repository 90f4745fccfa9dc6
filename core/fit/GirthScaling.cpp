#include "core/fit/GirthScaling.h"

#include "core/measure/Circumference.h"

#include <cmath>
#include <numbers>
#include <variant>

namespace mensura {

namespace {

// The part's vertices as weights, 1 inside, fading over a few rings outside it, so that no
// crease forms where the part meets its neighbour.
Eigen::VectorXd partWeights(const Faces& faces, const MeasurementSet& set,
                            const MeshTopology& topology, int part) {
  const int n = topology.vertexCount();
  if (part < 0) return Eigen::VectorXd::Ones(n);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  for (const int f : set.parts[std::size_t(part)].faces)
    for (int k = 0; k < 3; ++k) w(faces(f, k)) = 1.0;
  for (int pass = 0; pass < 4; ++pass) {
    Eigen::VectorXd next = w;
    for (int v = 0; v < n; ++v) {
      const auto nb = topology.neighbours(v);
      double sum = w(v);
      for (const int u : nb) sum += w(u);
      next(v) = sum / double(nb.size() + 1);
    }
    w = next;
  }
  return w;
}

// The displacement that scales the girth's part by 1 + 1 about its slice: the radial offset of
// each vertex from the slice's centre, weighted by the part and by cos^2 of its distance from
// the plane over one radius.
Vertices unitScaling(const Vertices& v, const Faces& faces, const MeasurementSet& set,
                     const MeshTopology& topology, const CircumferenceDefinition& d,
                     const Linearisation& girth) {
  const Plane plane = VertexPlane{d.point, d.normal, d.normalAxis}.on(v);
  const Eigen::Vector3d normal = plane.normal.normalized();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double perimeter = 0.0;
  for (const Segment& s : girth.segments) {
    const Eigen::Vector3d a = s.from.position(v), b = s.to.position(v);
    const double length = (b - a).norm();
    centre += 0.5 * length * (a + b);
    perimeter += length;
  }
  Vertices out = Vertices::Zero(v.rows(), 3);
  if (!(perimeter > 0.0)) return out;
  centre /= perimeter;
  const double reach = perimeter / (2.0 * std::numbers::pi);
  const Eigen::VectorXd inPart = partWeights(faces, set, topology, d.part);
  for (Eigen::Index i = 0; i < v.rows(); ++i) {
    if (inPart(i) == 0.0) continue;
    const Eigen::Vector3d offset = v.row(i).transpose() - centre;
    const double along = normal.dot(v.row(i).transpose() - plane.origin);
    if (std::abs(along) >= reach) continue;
    const double fade = std::pow(std::cos(0.5 * std::numbers::pi * along / reach), 2);
    out.row(i) = inPart(i) * fade * (offset - normal.dot(offset) * normal).transpose();
  }
  return out;
}

} // namespace

Vertices scaleGirths(const Vertices& vertices, const Faces& faces, const MeasurementSet& set,
                     const Measurer& measurer, const MeshTopology& topology,
                     const std::vector<std::pair<int, double>>& girths) {
  std::vector<Vertices> unit;
  std::vector<double> targets;
  std::vector<int> index;
  for (const auto& [i, target] : girths) {
    const auto* d = std::get_if<CircumferenceDefinition>(&set.measurements[std::size_t(i)].shape);
    if (!d) continue;
    const Linearisation girth = measurer.linearise(i, vertices);
    if (girth.defect != MeasurementDefect::None) continue;
    unit.push_back(unitScaling(vertices, faces, set, topology, *d, girth));
    targets.push_back(target);
    index.push_back(i);
  }
  if (unit.empty()) return vertices;
  // Each girth scales with its own factor at its plane; the neighbours' fading tails are
  // what couples them, so a fixed point on the ratios converges in a few rounds.
  std::vector<double> scale(unit.size(), 0.0);
  Vertices out = vertices;
  for (int round = 0; round < 10; ++round) {
    bool met = true;
    for (std::size_t k = 0; k < unit.size(); ++k) {
      const double value = measurer.linearise(index[k], out).value;
      if (!(value > 0.0)) return vertices;
      met &= std::abs(value - targets[k]) < 0.1;
      scale[k] = (1.0 + scale[k]) * targets[k] / value - 1.0;
    }
    if (met) break;
    out = vertices;
    for (std::size_t k = 0; k < unit.size(); ++k) out += scale[k] * unit[k];
  }
  return out;
}

} // namespace mensura
