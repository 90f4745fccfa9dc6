#pragma once
// The analytic training set of the I/O and CLI tests: closed, capped 12-sided prisms ("cylinders")
// of one topology, standing on the floor (y = 0, up = +y, front = +z), with landmarks, body parts
// and one measurement of every kind whose value is known in closed form. The same set is kept
// on disk in tests/data/sets/cylinders (ASCII PLY and OBJ, readable by hand).
//
// Vertices: 0 = bottom centre, 1 + k*12 + j = ring k (k = 0..4 at y = k*h/4), corner j at angle
// 2*pi*j/12 (x = r cos, z = r sin), 61 = top centre. Faces: 0..11 bottom cap, 12..107 side,
// 108..119 top cap, all counter-clockwise seen from outside.

#include "core/model/TrainingSet.h"

#include <cmath>
#include <map>
#include <string>

namespace mensura::test {

struct CylinderSet {
  static constexpr int sides = 12;
  static constexpr int rings = 5;
  static constexpr int vertexCount = 2 + sides * rings;
  static constexpr int faceCount = 2 * sides + 2 * sides * (rings - 1);

  static int ring(int k, int j) { return 1 + k * sides + (j % sides); }

  static TriangleMesh mesh(double r, double h) {
    TriangleMesh m;
    m.vertices.resize(vertexCount, 3);
    m.vertices.row(0) << 0, 0, 0;
    for (int k = 0; k < rings; ++k)
      for (int j = 0; j < sides; ++j) {
        const double angle = 2.0 * M_PI * j / sides;
        m.vertices.row(ring(k, j)) << r * std::cos(angle), h * k / (rings - 1), r * std::sin(angle);
      }
    m.vertices.row(vertexCount - 1) << 0, h, 0;
    m.faces.resize(faceCount, 3);
    int f = 0;
    for (int j = 0; j < sides; ++j)
      m.faces.row(f++) << 0, ring(0, j), ring(0, j + 1);
    for (int k = 0; k + 1 < rings; ++k)
      for (int j = 0; j < sides; ++j) {
        const int a = ring(k, j), b = ring(k, j + 1), c = ring(k + 1, j + 1), d = ring(k + 1, j);
        m.faces.row(f++) << a, d, c;
        m.faces.row(f++) << a, c, b;
      }
    for (int j = 0; j < sides; ++j)
      m.faces.row(f++) << vertexCount - 1, ring(rings - 1, j + 1), ring(rings - 1, j);
    return m;
  }

  // The subjects: (id, radius, height, sex, age).
  struct Subject {
    const char* id;
    double radius, height;
    const char* sex;
    int age;
  };
  static constexpr Subject subjects[] = {
      {"c1", 100.0, 1000.0, "female", 31},
      {"c2", 120.0, 1200.0, "male", 45},
      {"c3", 80.0, 900.0, "female", 22},
  };

  static MeasurementSet measurementSet() {
    MeasurementSet s;
    s.up = Eigen::Vector3d::UnitY();
    s.front = Eigen::Vector3d::UnitZ();
    s.landmarks = {{"bottom_centre", 0},   {"top_centre", vertexCount - 1},
                   {"base_0", ring(0, 0)}, {"rim_0", ring(4, 0)},
                   {"mid_0", ring(2, 0)},  {"mid_3", ring(2, 3)},
                   {"mid_6", ring(2, 6)},  {"mid_9", ring(2, 9)}};
    BodyPart side{"side", {}}, caps{"caps", {}};
    for (int f = 0; f < faceCount; ++f)
      (f >= sides && f < faceCount - sides ? side : caps).faces.push_back(f);
    s.parts = {side, caps};
    const int top = vertexCount - 1, mid0 = ring(2, 0), mid3 = ring(2, 3), mid6 = ring(2, 6),
              mid9 = ring(2, 9);
    using G = MeasurementGroup;
    s.measurements = {
        {"stature", "Stature", G::Heights, "stature", HeightDefinition{top, -1}},
        {"mid_height", "Mid height", G::Heights, "", HeightDefinition{mid0, 0}},
        {"chord", "Quarter chord", G::Breadths, "", EuclideanDefinition{mid0, mid3}},
        {"side_line", "Side line", G::Lengths, "", GeodesicDefinition{ring(0, 0), ring(4, 0)}},
        {"quarter_arc", "Quarter arc", G::Lengths, "", GeodesicDefinition{mid0, mid3}},
        {"waist", "Waist", G::Circumferences, "",
         CircumferenceDefinition{mid0, Eigen::Vector3d::UnitY(), std::nullopt, 0}},
        {"waist_along_axis", "Waist along the axis", G::Circumferences, "",
         CircumferenceDefinition{mid0, Eigen::Vector3d::UnitY(), std::array<int, 2>{0, top}, -1}},
        {"sagittal", "Sagittal", G::Circumferences, "",
         CircumferenceDefinition{top, Eigen::Vector3d::UnitX(), std::nullopt, -1}},
        {"ring_composite", "Ring of four arcs", G::Circumferences, "",
         CompositeDefinition{{{mid0, mid3}, {mid3, mid6}, {mid6, mid9}, {mid9, mid0}}}},
    };
    return s;
  }

  // The value of every measurement on the cylinder of radius r and height h.
  static std::map<std::string, double> expected(double r, double h) {
    const double side = 2.0 * r * std::sin(M_PI / sides); // one polygon edge
    return {{"stature", h},
            {"mid_height", h / 2},
            {"chord", r * std::sqrt(2.0)},
            {"side_line", h},
            {"quarter_arc", 3 * side},
            {"waist", sides * side},
            {"waist_along_axis", sides * side},
            {"sagittal", 2 * h + 4 * r},
            {"ring_composite", sides * side}};
  }

  static TrainingSet trainingSet() {
    TrainingSet set;
    set.name = "Analytic cylinders";
    set.templateMesh = mesh(100.0, 1000.0);
    set.measurementSet = measurementSet();
    for (const Subject& s : subjects)
      set.subjects.push_back({s.id,
                              mesh(s.radius, s.height).vertices,
                              {{"sex", s.sex}, {"age", std::to_string(s.age)}}});
    return set;
  }
};

} // namespace mensura::test
