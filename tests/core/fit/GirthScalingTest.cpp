#include "core/fit/GirthScaling.h"

#include "../model/ToyPopulation.h"
#include "core/mesh/AnalyticShapes.h"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace mensura;

namespace {
// A cylinder of radius 100 mm from y = 0 to 1000 with rings every 25 mm (or 12.5 mm), girths
// around rings.
constexpr double kRadius = 100.0;
constexpr int kSegments = 64;

struct Cylinder {
  int rings;
  TriangleMesh mesh;
  MeshTopology topology;
  MeasurementSet set;
  std::unique_ptr<Measurer> measurer;

  explicit Cylinder(const std::vector<int>& girthRings, int ringCount = 41)
      : rings(ringCount), mesh(cappedCylinder(kRadius, 1000.0, kSegments, ringCount)),
        topology(mesh.faces) {
    for (const int ring : girthRings)
      set.measurements.push_back(test::toyDefinition(
          "girth_" + std::to_string(ring),
          CircumferenceDefinition{ring * kSegments, Eigen::Vector3d::UnitY(), {}, -1}));
    measurer = std::make_unique<Measurer>(mesh.faces, set);
  }
  double girth(int i, const Vertices& v) const { return measurer->linearise(i, v).value; }
};

double radiusOf(const Vertices& v, int i) {
  return std::hypot(v(i, 0), v(i, 2));
}
} // namespace

class GirthScalingTest : public QObject {
  Q_OBJECT
private slots:
  void oneGirthIsMetAndTheBodyScalesOnlyNearItsPlane() {
    const Cylinder c({20}); // y = 500
    const double before = c.girth(0, c.mesh.vertices);
    const Vertices out = scaleGirths(c.mesh.vertices, c.mesh.faces, c.set, *c.measurer,
                                     c.topology, {{0, 1.2 * before}});
    QVERIFY(std::abs(c.girth(0, out) - 1.2 * before) < 0.1);
    for (Eigen::Index i = 0; i < out.rows(); ++i) {
      QCOMPARE(out(i, 1), c.mesh.vertices(i, 1)); // heights never change
      const double along = std::abs(c.mesh.vertices(i, 1) - 500.0);
      const double reach = before / (2.0 * std::numbers::pi); // one radius
      if (along >= reach) {
        QCOMPARE(out.row(i), c.mesh.vertices.row(i));
      } else if (radiusOf(c.mesh.vertices, int(i)) > 1.0) {
        // Radially out by cos^2 of the distance from the plane: the ring at the plane by 20 %.
        const double fade = std::pow(std::cos(0.5 * std::numbers::pi * along / reach), 2);
        QVERIFY(std::abs(radiusOf(out, int(i)) - kRadius * (1.0 + 0.2 * fade)) < 0.5);
      }
    }
  }

  void neighbouringGirthsAreMetTogether() {
    const Cylinder c({18, 20}); // y = 450 and 500: each in the other's fading tail
    const double a = c.girth(0, c.mesh.vertices), b = c.girth(1, c.mesh.vertices);
    const Vertices out = scaleGirths(c.mesh.vertices, c.mesh.faces, c.set, *c.measurer,
                                     c.topology, {{0, 1.1 * a}, {1, 0.9 * b}});
    QVERIFY2(std::abs(c.girth(0, out) - 1.1 * a) < 0.1, qPrintable(QString::number(c.girth(0, out))));
    QVERIFY2(std::abs(c.girth(1, out) - 0.9 * b) < 0.1, qPrintable(QString::number(c.girth(1, out))));
  }

  void girthsAlreadyMetAndOtherMeasurementsLeaveTheBodyAlone() {
    Cylinder c({20});
    c.set.measurements.push_back(test::toyDefinition("stature", HeightDefinition{kSegments * c.rings + 1, -1}));
    c.measurer = std::make_unique<Measurer>(c.mesh.faces, c.set);
    const double before = c.girth(0, c.mesh.vertices);
    QCOMPARE(scaleGirths(c.mesh.vertices, c.mesh.faces, c.set, *c.measurer, c.topology,
                         {{0, before}, {1, 1500.0}}),
             c.mesh.vertices);
    QCOMPARE(scaleGirths(c.mesh.vertices, c.mesh.faces, c.set, *c.measurer, c.topology, {}),
             c.mesh.vertices);
  }

  void aPartOutsideTheGirthsPartDoesNotMove() {
    Cylinder c({36}, 81); // y = 450, rings every 12.5 mm
    // The part: the faces below y = 475. Its weight fades over four rings above (to 525); the
    // girth's reach, one radius, goes to 550.
    BodyPart lower{"lower", {}};
    for (int f = 0; f < int(c.mesh.faces.rows()); ++f)
      if (c.mesh.vertices(c.mesh.faces(f, 0), 1) < 476.0 &&
          c.mesh.vertices(c.mesh.faces(f, 1), 1) < 476.0 &&
          c.mesh.vertices(c.mesh.faces(f, 2), 1) < 476.0)
        lower.faces.push_back(f);
    c.set.parts = {lower};
    std::get<CircumferenceDefinition>(c.set.measurements[0].shape).part = 0;
    c.measurer = std::make_unique<Measurer>(c.mesh.faces, c.set);
    const double before = c.girth(0, c.mesh.vertices);
    const Vertices out = scaleGirths(c.mesh.vertices, c.mesh.faces, c.set, *c.measurer,
                                     c.topology, {{0, 1.1 * before}});
    QVERIFY(std::abs(c.girth(0, out) - 1.1 * before) < 0.1);
    int moved = 0, still = 0;
    for (Eigen::Index i = 0; i < out.rows(); ++i) {
      const double y = c.mesh.vertices(i, 1);
      if (y > 530.0 && y < 550.0) {
        QCOMPARE(out.row(i), c.mesh.vertices.row(i));
        ++still;
      }
      if (y > 420.0 && y < 470.0 && radiusOf(out, int(i)) > radiusOf(c.mesh.vertices, int(i)))
        ++moved;
    }
    QCOMPARE(still, kSegments); // the ring at y = 537.5
    QCOMPARE(moved, 4 * kSegments);
  }
};

QTEST_APPLESS_MAIN(GirthScalingTest)
#include "GirthScalingTest.moc"
