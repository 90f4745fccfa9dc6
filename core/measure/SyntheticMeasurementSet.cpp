#include "core/measure/SyntheticMeasurementSet.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mensura {
namespace {

struct Frame {
  Eigen::Vector3d up, side, front, centre;
  double bottom = 0, height = 0;
};

Frame frameOf(const TriangleMesh& mesh, const Eigen::Vector3d& up) {
  Frame f;
  f.up = up.normalized();
  f.side = f.up.unitOrthogonal();
  f.front = f.up.cross(f.side);
  const Eigen::VectorXd heights = mesh.vertices * f.up;
  f.bottom = heights.minCoeff();
  f.height = heights.maxCoeff() - f.bottom;
  f.centre = mesh.vertices.colwise().mean().transpose();
  return f;
}

class Builder {
public:
  Builder(const TriangleMesh& mesh, const Eigen::Vector3d& up)
      : mesh_(mesh), frame_(frameOf(mesh, up)) {
    set_.up = frame_.up;
    set_.front = frame_.front;
  }

  // The vertex near height fraction `level` furthest out at `degrees` about the axis.
  int landmark(double level, double degrees) {
    std::string name = "l"; // appended: "l" + std::to_string(...) trips GCC 12's -Wrestrict
    name += std::to_string(int(std::lround(level * 100)));
    name += '_';
    name += std::to_string(int(std::lround(degrees)));
    if (const auto it = set_.landmarks.find(name); it != set_.landmarks.end()) return it->second;
    const double a = degrees * std::numbers::pi / 180;
    const Eigen::Vector3d direction = std::cos(a) * frame_.side + std::sin(a) * frame_.front;
    const double y = frame_.bottom + level * frame_.height;
    int best = -1;
    double bestScore = -1e300;
    for (double band = 0.01; best < 0; band *= 2)
      for (int v = 0; v < mesh_.vertexCount(); ++v) {
        const Eigen::Vector3d x = mesh_.vertices.row(v).transpose() - frame_.centre;
        if (std::abs(mesh_.vertices.row(v).dot(frame_.up) - y) > band * frame_.height) continue;
        if (const double score = direction.dot(x); score > bestScore) {
          bestScore = score;
          best = v;
        }
      }
    set_.landmarks[name] = best;
    return best;
  }

  // The faces whose centroids lie within `halfWidth` (a fraction of the height) of `level`.
  int band(double level, double halfWidth) {
    BodyPart part{"band_" + std::to_string(int(std::lround(level * 100))), {}};
    for (int f = 0; f < mesh_.faceCount(); ++f) {
      const Eigen::Vector3d c =
          (mesh_.vertices.row(mesh_.faces(f, 0)) + mesh_.vertices.row(mesh_.faces(f, 1)) +
           mesh_.vertices.row(mesh_.faces(f, 2)))
              .transpose() /
          3.0;
      if (std::abs((c.dot(frame_.up) - frame_.bottom) / frame_.height - level) <= halfWidth)
        part.faces.push_back(f);
    }
    set_.parts.push_back(std::move(part));
    return static_cast<int>(set_.parts.size()) - 1;
  }

  void add(std::string name, MeasurementGroup group, MeasurementShape shape) {
    MeasurementDefinition m;
    m.label = name;
    m.name = std::move(name);
    m.group = group;
    m.shape = std::move(shape);
    set_.measurements.push_back(std::move(m));
  }

  const Frame& frame() const { return frame_; }
  MeasurementSet take() { return std::move(set_); }

private:
  const TriangleMesh& mesh_;
  Frame frame_;
  MeasurementSet set_;
};

std::string percent(double x) {
  return std::to_string(int(std::lround(x * 100)));
}

} // namespace

MeasurementSet syntheticMeasurementSet(const TriangleMesh& mesh, const Eigen::Vector3d& up) {
  if (mesh.vertexCount() == 0 || mesh.faceCount() == 0)
    throw std::invalid_argument("synthetic measurement set: the mesh is empty");
  Builder b(mesh, up);
  using G = MeasurementGroup;

  b.add("stature", G::Heights, HeightDefinition{b.landmark(1.0, 0), -1});
  b.add("height_45", G::Heights, HeightDefinition{b.landmark(0.45, 90), -1});
  b.add("height_60_to_82", G::Heights, HeightDefinition{b.landmark(0.82, 0), b.landmark(0.6, 0)});

  // 14 limb-like straight lengths, as the paper's.
  const double lengths[14][4] = {
      {0.03, 0, 0.25, 0},     {0.03, 180, 0.25, 180}, {0.25, 0, 0.47, 0},
      {0.25, 180, 0.47, 180}, {0.5, 90, 0.8, 90},     {0.8, 0, 0.9, 45},
      {0.8, 180, 0.9, 135},   {0.55, 0, 0.75, 0},     {0.55, 180, 0.75, 180},
      {0.35, 0, 0.55, 0},     {0.35, 180, 0.55, 180}, {0.9, 90, 1.0, 0},
      {0.1, 90, 0.1, 270},    {0.6, 45, 0.6, 225}};
  for (const auto& l : lengths)
    b.add("length_" + percent(l[0]) + "_" + percent(l[2]) + "_" + std::to_string(int(l[1])),
          G::Lengths, EuclideanDefinition{b.landmark(l[0], l[1]), b.landmark(l[2], l[3])});

  const double paths[4][4] = {
      {0.3, 0, 0.6, 45}, {0.5, 90, 0.9, 90}, {0.1, 180, 0.4, 270}, {0.7, 0, 0.7, 180}};
  for (const auto& p : paths)
    b.add("geodesic_" + percent(p[0]) + "_" + percent(p[2]) + "_" + std::to_string(int(p[1])),
          G::Lengths, GeodesicDefinition{b.landmark(p[0], p[1]), b.landmark(p[2], p[3])});

  // Circumferences: four on bands (as chest, waist, hip and thigh on their parts), three on the
  // whole mesh, one of them with its normal along two landmarks (as the neck) and one tilted.
  for (const double level : {0.2, 0.35, 0.5, 0.62})
    b.add("circumference_" + percent(level), G::Circumferences,
          CircumferenceDefinition{b.landmark(level, 0), b.frame().up, {}, b.band(level, 0.1)});
  b.add("circumference_72", G::Circumferences,
        CircumferenceDefinition{b.landmark(0.72, 0), b.frame().up, {}, -1});
  b.add("circumference_85_axis", G::Circumferences,
        CircumferenceDefinition{b.landmark(0.85, 0), b.frame().up,
                                std::array<int, 2>{b.landmark(0.8, 90), b.landmark(0.9, 90)}, -1});
  b.add("circumference_95_tilted", G::Circumferences,
        CircumferenceDefinition{
            b.landmark(0.95, 0), (b.frame().up + 0.3 * b.frame().front).normalized(), {}, -1});

  // Composites of 4 geodesics around a level, as the paper's knee and arm circumferences.
  for (const double level : {0.3, 0.55}) {
    CompositeDefinition c;
    for (int q = 0; q < 4; ++q)
      c.paths.push_back({b.landmark(level, 90.0 * q), b.landmark(level, 90.0 * ((q + 1) % 4))});
    b.add("composite_" + percent(level), G::Circumferences, c);
  }
  return b.take();
}

} // namespace mensura
