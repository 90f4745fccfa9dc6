#pragma once
// A small registered population with known structure, for the model and fit tests: the
// analytic body-sized test mesh (a 1700 mm capped cylinder whose radius varies with height and
// angle) deformed per subject by a few smooth modes (stature, girth, two local bulges, an
// ellipse) with seeded N(0, 1) coefficients, plus one measurement of every kind.

#include "core/measure/MeasurementDefinition.h"
#include "core/mesh/AnalyticShapes.h"
#include "core/model/TrainingSet.h"

#include <cmath>
#include <random>
#include <string>

namespace mensura::test {

struct ToyLayout {
  int segments = 0, rings = 0;
  int at(int ring, int j) const { return ring * segments + ((j % segments) + segments) % segments; }
  int bottomCentre() const { return rings * segments; }
  int topCentre() const { return rings * segments + 1; }
  int ringAt(double y) const { return static_cast<int>(std::lround(y / 1700.0 * (rings - 1))); }
};

inline ToyLayout toyLayout(int approxVertices) {
  ToyLayout l;
  l.segments = bodySizedTestMeshSegments(approxVertices);
  l.rings = static_cast<int>(bodySizedTestMesh(approxVertices).vertices.rows() - 2) / l.segments;
  return l;
}

inline MeasurementDefinition toyDefinition(std::string name, MeasurementShape shape) {
  MeasurementDefinition m;
  m.name = std::move(name);
  m.label = m.name;
  m.shape = std::move(shape);
  return m;
}

inline MeasurementSet toyMeasurements(const ToyLayout& l) {
  MeasurementSet set;
  set.landmarks["top"] = l.topCentre();
  const int waist = l.ringAt(1000), hip = l.ringAt(520), chest = l.ringAt(1300);
  const int s = l.segments;
  set.measurements = {
      toyDefinition("stature", HeightDefinition{l.topCentre(), -1}),
      toyDefinition("trunk_height", HeightDefinition{l.at(l.ringAt(1400), 0), l.at(hip, s / 2)}),
      toyDefinition("diagonal", EuclideanDefinition{l.at(l.ringAt(200), 0),
                                                    l.at(l.ringAt(1500), s / 2)}),
      toyDefinition("side_length", GeodesicDefinition{l.at(l.ringAt(400), 0),
                                                      l.at(l.ringAt(1200), s / 4)}),
      toyDefinition("waist", CircumferenceDefinition{l.at(waist, 0), Eigen::Vector3d::UnitY(),
                                                     {}, -1}),
      // tilted, so the plane cuts edges between vertices
      toyDefinition("hip", CircumferenceDefinition{l.at(hip, 0), Eigen::Vector3d(0.15, 1, 0.05),
                                                   {}, -1}),
      toyDefinition("chest_geodesics",
                    CompositeDefinition{{{l.at(chest, 0), l.at(chest, s / 4)},
                                         {l.at(chest, s / 4), l.at(chest, s / 2)},
                                         {l.at(chest, s / 2), l.at(chest, 3 * s / 4)},
                                         {l.at(chest, 3 * s / 4), l.at(chest, 0)}}}),
  };
  return set;
}

// Subject vertices for mode coefficients c (any count; missing ones are 0).
inline Vertices toySubject(const Vertices& base, const std::vector<double>& c) {
  const auto coef = [&](std::size_t i) { return i < c.size() ? c[i] : 0.0; };
  Vertices v = base;
  for (Eigen::Index i = 0; i < v.rows(); ++i) {
    const double x = base(i, 0), y = base(i, 1), z = base(i, 2);
    const double bulgeA = std::exp(-std::pow((y - 1000.0) / 150.0, 2));
    const double bulgeB = std::exp(-std::pow((y - 520.0) / 150.0, 2));
    const double radial = 1.0 + 0.05 * coef(1) + 0.06 * coef(2) * bulgeA + 0.06 * coef(3) * bulgeB;
    v(i, 0) = x * radial * (1.0 + 0.04 * coef(4));
    v(i, 2) = z * radial * (1.0 - 0.04 * coef(4));
    v(i, 1) = y * (1.0 + 0.035 * coef(0)) + 8.0 * coef(5) * std::sin(y / 300.0);
    // a little high-frequency texture, so the PCA has many small components
    v(i, 0) += 0.4 * coef(6) * std::sin(y / 37.0);
    v(i, 2) += 0.4 * coef(7) * std::cos(y / 23.0 + x / 50.0);
  }
  return v;
}

inline std::vector<double> toyCoefficients(std::mt19937& rng, int modes = 8) {
  std::normal_distribution<double> normal;
  std::vector<double> c(static_cast<std::size_t>(modes));
  for (double& x : c)
    x = normal(rng);
  return c;
}

inline TrainingSet toyTrainingSet(int subjects, int approxVertices = 3000, unsigned seed = 7) {
  const TriangleMesh base = bodySizedTestMesh(approxVertices);
  TrainingSet set;
  set.name = "toy";
  set.templateMesh = base;
  set.measurementSet = toyMeasurements(toyLayout(approxVertices));
  std::mt19937 rng(seed);
  for (int s = 0; s < subjects; ++s) {
    std::string id = "s"; // (not "s" + ...: GCC 12 warns falsely, bug 105329)
    id += std::to_string(s);
    set.subjects.push_back({id, toySubject(base.vertices, toyCoefficients(rng)), {}});
  }
  return set;
}

} // namespace mensura::test
