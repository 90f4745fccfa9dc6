#pragma once
// A small analytic population for the GUI tests: 30 "bodies" of one topology, each a capped
// cylinder whose height, girth profile and cross-section vary smoothly from subject to subject,
// with one measurement of each kind (a height, circumferences, a breadth, a length, a mass). Trains in a
// fraction of a second, so the GUI tests run in seconds. Y is up, the bodies face +z.

#include "core/mesh/AnalyticShapes.h"
#include "core/model/Training.h"
#include "core/model/TrainingSet.h"

#include <cmath>
#include <memory>
#include <random>

namespace mensura::test {

inline constexpr int populationSegments = 24;
inline constexpr int populationRings = 18;
inline int ringVertex(int ring, int j) {
  return ring * populationSegments + j;
}
inline int topCentre() {
  return populationSegments * populationRings + 1;
}

inline TrainingSet testPopulation(int subjects = 30, unsigned seed = 7) {
  TrainingSet set;
  set.name = "test cylinders";
  set.templateMesh = cappedCylinder(150.0, 1700.0, populationSegments, populationRings);
  MeasurementSet& m = set.measurementSet;
  m.landmarks = {{"top", topCentre()},
                 {"waist_front", ringVertex(9, 18)},
                 {"hip_front", ringVertex(5, 18)},
                 {"left", ringVertex(12, 0)},
                 {"right", ringVertex(12, 12)}};
  const auto add = [&](std::string name, std::string label, MeasurementGroup group,
                       MeasurementShape shape) {
    MeasurementDefinition d;
    d.name = std::move(name);
    d.label = std::move(label);
    d.group = group;
    d.shape = std::move(shape);
    m.measurements.push_back(std::move(d));
  };
  add("stature", "Stature", MeasurementGroup::Heights, HeightDefinition{topCentre(), -1});
  add("side_length", "Side length", MeasurementGroup::Lengths,
      GeodesicDefinition{ringVertex(2, 0), ringVertex(15, 0)});
  add("waist_circumference", "Waist circumference", MeasurementGroup::Circumferences,
      CircumferenceDefinition{ringVertex(9, 18), Eigen::Vector3d::UnitY(), std::nullopt, -1});
  add("hip_circumference", "Hip circumference", MeasurementGroup::Circumferences,
      CircumferenceDefinition{ringVertex(5, 18), Eigen::Vector3d::UnitY(), std::nullopt, -1});
  add("chest_breadth", "Chest breadth", MeasurementGroup::Breadths,
      EuclideanDefinition{ringVertex(12, 0), ringVertex(12, 12)});
  add("body_mass", "Body weight", MeasurementGroup::Mass, MassDefinition{1000.0}); // ~120 kg
  set.measurementSet.up = Eigen::Vector3d::UnitY();
  set.measurementSet.front = Eigen::Vector3d::UnitZ();

  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int s = 0; s < subjects; ++s) {
    const double height = 1.0 + 0.05 * n(rng), girth = 1.0 + 0.08 * n(rng);
    const double belly = 0.06 * n(rng), taper = 0.08 * n(rng), flat = 0.06 * n(rng);
    TrainingSubject subject;
    subject.id = std::string("s").append(std::to_string(s + 1)); // "s" + ...: a GCC 12 -Wrestrict false positive
    subject.vertices = set.templateMesh.vertices;
    for (Eigen::Index i = 0; i < subject.vertices.rows(); ++i) {
      auto v = subject.vertices.row(i);
      const double t = v.y() / 1700.0; // 0 at the floor, 1 at the top
      const double radial = girth * (1.0 + belly * std::sin(M_PI * t) + taper * (t - 0.5));
      v.x() *= radial * (1.0 + flat);
      v.z() *= radial * (1.0 - flat);
      v.y() *= height;
    }
    set.subjects.push_back(std::move(subject));
  }
  return set;
}

inline std::shared_ptr<const Model> testModel() {
  static const std::shared_ptr<const Model> model =
      std::make_shared<const Model>(trainModel(testPopulation()));
  return model;
}

} // namespace mensura::test
