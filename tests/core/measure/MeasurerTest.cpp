#include "core/measure/Measurer.h"

#include "MeasureTestSupport.h"
#include "core/mesh/AnalyticShapes.h"
#include "core/mesh/MeshTopology.h"

#include <QtTest>

#include <cmath>
#include <numbers>
#include <thread>

using namespace mensura;

namespace {
// A capped cylinder, r = 100, h = 400, 32 segments, 9 rings 50 mm apart.
constexpr int n = 32, rings = 9;
constexpr double r = 100, h = 400;
constexpr int bottomCentre = n * rings, topCentre = n * rings + 1;
constexpr int at(int ring, int j) {
  return ring * n + j;
}
const double polygonPerimeter = 2 * n * r * std::sin(std::numbers::pi / n);

MeasurementDefinition define(std::string name, MeasurementShape shape) {
  MeasurementDefinition m;
  m.name = std::move(name);
  m.shape = std::move(shape);
  return m;
}

// One measurement of every kind (and every way of giving a circumference's plane).
MeasurementSet cylinderSet() {
  MeasurementSet set;
  BodyPart band{"band", {}}; // the side faces between rings 2 and 6
  for (int f = 2 * n * 2; f < 2 * n * 6; ++f)
    band.faces.push_back(f);
  set.parts.push_back(band);
  set.measurements = {
      define("euclidean", EuclideanDefinition{at(0, 0), at(8, 16)}),
      define("geodesic", GeodesicDefinition{at(0, 0), at(8, 0)}),
      define("circumference_fixed",
             CircumferenceDefinition{at(4, 0), Eigen::Vector3d::UnitY(), {}, -1}),
      define("circumference_axis",
             CircumferenceDefinition{at(4, 3), Eigen::Vector3d::UnitY(),
                                     std::array<int, 2>{bottomCentre, topCentre}, -1}),
      define("circumference_part", CircumferenceDefinition{at(4, 0), {0, 1, 0}, {}, 0}),
      define("composite", CompositeDefinition{{{at(4, 0), at(4, 8)},
                                               {at(4, 8), at(4, 16)},
                                               {at(4, 16), at(4, 24)},
                                               {at(4, 24), at(4, 0)}}}),
      define("height_floor", HeightDefinition{topCentre, -1}),
      define("height_between", HeightDefinition{at(6, 0), at(2, 5)}),
      define("circumference_tilted", CircumferenceDefinition{at(4, 0), {0.3, 1, 0.2}, {}, -1}),
      define("mass", MassDefinition{1010.0}),
  };
  return set;
}

// Perimeter of the regular n-gon lifted onto the plane through (x0, y0, z0) with `normal`.
double liftedPolygonPerimeter(const Eigen::Vector3d& normal) {
  double total = 0;
  for (int j = 0; j < n; ++j) {
    const double a0 = 2 * std::numbers::pi * j / n, a1 = 2 * std::numbers::pi * (j + 1) / n;
    const double dx = r * (std::cos(a1) - std::cos(a0)), dz = -r * (std::sin(a1) - std::sin(a0));
    total += Eigen::Vector3d(dx, -(normal.x() * dx + normal.z() * dz) / normal.y(), dz).norm();
  }
  return total;
}

void expectInvalid(MeasurementShape shape, MeasurementSet set = {}) {
  const TriangleMesh mesh = cappedCylinder(r, h, n, rings);
  set.measurements.push_back(define("broken_one", std::move(shape)));
  try {
    Measurer(mesh.faces, set);
    QFAIL("no exception");
  } catch (const std::invalid_argument& e) {
    QVERIFY2(std::string(e.what()).find("'broken_one'") != std::string::npos, e.what());
  }
}
} // namespace

class MeasurerTest : public QObject {
  Q_OBJECT
private slots:
  void everyKindGivesItsAnalyticValue() {
    const TriangleMesh mesh = cappedCylinder(r, h, n, rings);
    const Measurer measurer(mesh.faces, cylinderSet());
    QCOMPARE(measurer.count(), 10);
    const Eigen::VectorXd v = measurer.measureAll(mesh.vertices);
    QVERIFY(std::abs(v[0] - std::hypot(2 * r, h)) < 1e-9);
    QVERIFY(std::abs(v[1] - h) < 1e-9);
    QVERIFY(std::abs(v[2] - polygonPerimeter) < 1e-9);
    QVERIFY(std::abs(v[3] - polygonPerimeter) < 1e-9);
    QVERIFY(std::abs(v[4] - polygonPerimeter) < 1e-9);
    QVERIFY(std::abs(v[5] - polygonPerimeter) < 1e-9); // 4 x 8 ring edges
    QVERIFY(std::abs(v[6] - h) < 1e-9);
    QVERIFY(std::abs(v[7] - 200) < 1e-9);
    const double tilted = liftedPolygonPerimeter(Eigen::Vector3d(0.3, 1, 0.2));
    QVERIFY2(std::abs(v[8] - tilted) < 1e-9, qPrintable(QString("%1 vs %2").arg(v[8]).arg(tilted)));
    QVERIFY(tilted > polygonPerimeter + 1); // the tilted slice is really different
    // The prism over the n-gon, 1010 kg/m^3: n/2 r^2 sin(2 pi / n) h mm^3 at 1.01e-6 kg/mm^3.
    const double prism = n / 2.0 * r * r * std::sin(2 * std::numbers::pi / n) * h;
    QVERIFY(std::abs(v[9] - 1.01e-6 * prism) < 1e-12);
    QVERIFY(measurer.linearise(9, mesh.vertices).segments.empty()); // energies take it whole
  }

  void linearisationSumsToTheValue() {
    const TriangleMesh mesh = cappedCylinder(r, h, n, rings);
    const Vertices v = test::perturbed(mesh.vertices, 0.5);
    const Measurer measurer(mesh.faces, cylinderSet());
    for (int i = 0; i < measurer.count(); ++i) {
      const Linearisation lin = measurer.linearise(i, v);
      if (measurer.set().measurements[std::size_t(i)].isMass()) continue; // no segments
      double sum = 0;
      for (const Segment& s : lin.segments)
        sum += lin.segmentLength(s, v);
      QVERIFY(std::abs(sum - lin.value) < 1e-9 * lin.value);
      QCOMPARE(lin.value, measurer.measure(i, v));
      const bool isHeight =
          measurer.set().measurements[std::size_t(i)].kind() == MeasurementKind::Height;
      QCOMPARE(lin.axis.has_value(), isHeight);
    }
    QCOMPARE(measurer.linearise(0, v).segments.size(), std::size_t(1)); // Euclidean
    QCOMPARE(measurer.linearise(6, v).segments.size(), std::size_t(1)); // height
    QVERIFY((*measurer.linearise(6, v).axis - Eigen::Vector3d::UnitY()).norm() < 1e-15);
    // Geodesic and composite: contiguous edge paths.
    const MeshTopology topology(mesh.faces);
    for (const int i : {1, 5}) {
      const Linearisation lin = measurer.linearise(i, v);
      for (const Segment& s : lin.segments) {
        QCOMPARE(s.from.a, s.from.b);
        QVERIFY(topology.findEdge(s.from.a, s.to.a) >= 0);
      }
      for (std::size_t k = 0; k + 1 < lin.segments.size(); ++k)
        QCOMPARE(lin.segments[k].to.a, lin.segments[k + 1].from.a);
    }
    // Circumference: a closed loop of hull edges.
    const Linearisation hull = measurer.linearise(2, v);
    QVERIFY(hull.segments.size() >= 3);
    for (std::size_t k = 0; k < hull.segments.size(); ++k) {
      const Segment& next = hull.segments[(k + 1) % hull.segments.size()];
      QCOMPARE(hull.segments[k].to.a, next.from.a);
      QCOMPARE(hull.segments[k].to.b, next.from.b);
      QCOMPARE(hull.segments[k].to.t, next.from.t);
    }
  }

  void gradientsAgreeWithFiniteDifferencesForEveryMeasurement() {
    const TriangleMesh mesh = cappedCylinder(r, h, n, rings);
    const Vertices v = test::perturbed(mesh.vertices, 0.5);
    const MeasurementSet set = cylinderSet();
    const Measurer measurer(mesh.faces, set);
    const MeshTopology topology(mesh.faces);
    for (int i = 0; i < measurer.count(); ++i) {
      const auto& shape = set.measurements[std::size_t(i)].shape;
      std::vector<int> landmarks;
      if (const auto* c = std::get_if<CircumferenceDefinition>(&shape)) {
        landmarks.push_back(c->point);
        if (c->normalAxis)
          landmarks.insert(landmarks.end(), c->normalAxis->begin(), c->normalAxis->end());
      }
      if (const auto* e = std::get_if<HeightDefinition>(&shape)) landmarks.push_back(e->top);
      qInfo() << "measurement" << set.measurements[std::size_t(i)].name.c_str();
      test::compareWithFiniteDifferences([&](const Vertices& x) { return measurer.measure(i, x); },
                                         measurer.gradient(i, v), v, topology, landmarks);
      if (QTest::currentTestFailed()) return;
    }
  }

  void gradientOfAHeightToTheFloorMovesTheLowestVertex() {
    const TriangleMesh mesh = cappedCylinder(r, h, n, rings);
    const Vertices v = test::perturbed(mesh.vertices, 0.5);
    const Measurer measurer(mesh.faces, cylinderSet());
    const VertexGradient g = measurer.gradient(6, v);
    QCOMPARE(g.size(), std::size_t(2));
    Eigen::Index lowest = 0;
    v.col(1).minCoeff(&lowest);
    for (const auto& [vertex, d] : g) {
      QVERIFY(vertex == topCentre || vertex == int(lowest));
      QVERIFY((d - (vertex == topCentre ? 1.0 : -1.0) * Eigen::Vector3d::UnitY()).norm() < 1e-15);
    }
  }

  void constMethodsAreThreadSafe() {
    const TriangleMesh mesh = cappedCylinder(r, h, n, rings);
    const Measurer measurer(mesh.faces, cylinderSet());
    std::vector<Vertices> shapes;
    std::vector<Eigen::VectorXd> serial;
    for (unsigned s = 0; s < 4; ++s) {
      shapes.push_back(test::perturbed(mesh.vertices, 1.0, s));
      serial.push_back(measurer.measureAll(shapes.back()));
    }
    std::vector<int> mismatches(4, 0);
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < 4; ++t)
      threads.emplace_back([&, t] {
        for (int repeat = 0; repeat < 25; ++repeat) {
          if (measurer.measureAll(shapes[t]) != serial[t]) ++mismatches[t];
          for (int i = 0; i < measurer.count(); ++i)
            (void)measurer.gradient(i, shapes[t]);
        }
      });
    for (auto& t : threads)
      t.join();
    QCOMPARE(mismatches, std::vector<int>(4, 0));
  }

  void badDefinitionsAreRefusedByName() {
    const int vertices = n * rings + 2;
    expectInvalid(EuclideanDefinition{0, vertices});
    expectInvalid(GeodesicDefinition{-1, 3});
    expectInvalid(HeightDefinition{vertices + 5, -1});
    expectInvalid(HeightDefinition{3, -2});
    expectInvalid(CircumferenceDefinition{0, Eigen::Vector3d::Zero(), {}, -1});
    expectInvalid(CircumferenceDefinition{0, {0, std::nan(""), 1}, {}, -1});
    expectInvalid(CircumferenceDefinition{0, {0, 1, 0}, std::array<int, 2>{4, 4}, -1});
    expectInvalid(CircumferenceDefinition{0, {0, 1, 0}, std::array<int, 2>{4, vertices}, -1});
    expectInvalid(CircumferenceDefinition{0, {0, 1, 0}, {}, 0}); // no parts at all
    MeasurementSet withEmptyPart;
    withEmptyPart.parts.push_back({"empty", {}});
    expectInvalid(CircumferenceDefinition{0, {0, 1, 0}, {}, 0}, withEmptyPart);
    MeasurementSet withBadPart;
    withBadPart.parts.push_back({"bad", {1, 2, 100000}});
    expectInvalid(CircumferenceDefinition{0, {0, 1, 0}, {}, 0}, withBadPart);
    expectInvalid(CompositeDefinition{});
    expectInvalid(CompositeDefinition{{{0, 1}, {2, vertices}}});
    expectInvalid(MassDefinition{0.0});
    MeasurementSet withMass;
    withMass.measurements.push_back(define("mass", MassDefinition{1000.0}));
    expectInvalid(MassDefinition{1000.0}, withMass); // one body, one mass
    // An open mesh encloses no volume: the mass is refused with the count of its boundary edges.
    const TriangleMesh grid = flatGrid(4, 4, 10.0);
    MeasurementSet massOnly;
    massOnly.measurements.push_back(define("mass", MassDefinition{1000.0}));
    try {
      Measurer(grid.faces, massOnly);
      QFAIL("no exception");
    } catch (const std::invalid_argument& e) {
      QVERIFY2(std::string(e.what()).find("closed mesh, and this one has 16 boundary edges") !=
                   std::string::npos,
               e.what());
    }
  }

  void geodesicsBetweenSeparateComponentsAreRefused() {
    const TriangleMesh one = cappedCylinder(r, h, n, rings);
    const TriangleMesh two = merged(one, translated(one, {500, 0, 0}));
    MeasurementSet set;
    set.measurements.push_back(define("across", GeodesicDefinition{0, one.vertexCount()}));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Measurer(two.faces, set));
    set.measurements[0].shape =
        EuclideanDefinition{0, one.vertexCount()}; // fine as a straight line
    QCOMPARE(Measurer(two.faces, set).measure(0, two.vertices), 500.0);
  }

  void tooFewVerticesOrABadIndexAreRefusedWhenMeasuring() {
    const TriangleMesh mesh = cappedCylinder(r, h, n, rings);
    const Measurer measurer(mesh.faces, cylinderSet());
    const Vertices few = mesh.vertices.topRows(10);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, measurer.measure(0, few));
    QVERIFY_THROWS_EXCEPTION(std::out_of_range, measurer.measure(99, mesh.vertices));
  }

  void nanVerticesGiveNanNotACrash() {
    const TriangleMesh mesh = cappedCylinder(r, h, n, rings);
    const Measurer measurer(mesh.faces, cylinderSet());
    Vertices v = mesh.vertices;
    v.row(at(4, 0)).setConstant(std::nan("")); // on the circumferences and the composite
    v.row(at(0, 0)).setConstant(std::nan("")); // an end of the Euclidean distance
    const Eigen::VectorXd values = measurer.measureAll(v);
    QVERIFY(std::isnan(values[0]));
    QVERIFY(std::isnan(values[1])); // the geodesic from it
    QVERIFY(std::isnan(values[5])); // the composite through the other one
    for (int i = 0; i < measurer.count(); ++i)
      (void)measurer.gradient(i, v);
  }

  void upAxisIsNormalised() {
    const TriangleMesh mesh = cappedCylinder(r, h, n, rings);
    MeasurementSet set = cylinderSet();
    set.up = {0, 2, 0};
    const Measurer measurer(mesh.faces, set);
    QVERIFY(std::abs(measurer.measure(6, mesh.vertices) - h) < 1e-9);
    set.up = Eigen::Vector3d::Zero();
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Measurer(mesh.faces, set));
  }

  void moveKeepsTheMeasurer() {
    const TriangleMesh mesh = cappedCylinder(r, h, n, rings);
    Measurer a(mesh.faces, cylinderSet());
    Measurer b = std::move(a);
    QVERIFY(std::abs(b.measure(1, mesh.vertices) - h) < 1e-9);
  }
};

QTEST_APPLESS_MAIN(MeasurerTest)
#include "MeasurerTest.moc"
