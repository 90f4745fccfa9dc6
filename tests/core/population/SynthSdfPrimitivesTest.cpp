// The synthetic body's signed-distance primitives against shapes whose distances are known:
// smooth blends, frames, a capsule (exact), a sphere as an ellipsoid, a cylinder as a swept
// section (exact off its ends), and every primitive inside its bounds.
#include "core/population/synthetic/SdfPrimitives.h"

#include <QtTest>

#include <cmath>

using namespace mensura::synth;

namespace {
bool near(double a, double b, double tolerance = 1e-9) { return std::abs(a - b) <= tolerance; }

// A round cylinder of radius 50 along y from 0 to 100, squareness q.
SweptSection cylinder(double q) {
  SweptSection s;
  s.s0 = 0.0;
  s.s1 = 100.0;
  s.table = Profiles<6>({0.0, 100.0}, {{50, 50, 50, 0, 0, q}, {50, 50, 50, 0, 0, q}});
  return s;
}
} // namespace

class SynthSdfPrimitivesTest : public QObject {
  Q_OBJECT
private slots:
  void smoothBlends() {
    QCOMPARE(smoothMin(3.0, 5.0, 0.0), 3.0);
    QCOMPARE(smoothMin(3.0, 9.0, 4.0), 3.0);               // further apart than the radius
    QVERIFY(near(smoothMin(2.0, 2.0, 4.0), 2.0 - 1.0));    // equal: min - k / 4
    QVERIFY(smoothMin(2.0, 3.0, 4.0) < 2.0);               // below both in the blend
    QVERIFY(near(smoothMax(2.0, 3.0, 4.0), -smoothMin(-2.0, -3.0, 4.0)));
  }

  void framesAreOrthonormal() {
    const Frame f = Frame::fromYZ(Vec3(1, 2, 3), Vec3(0, 2, 0), Vec3(0.3, 0, 1));
    QVERIFY((f.axes.transpose() * f.axes - Eigen::Matrix3d::Identity()).norm() < 1e-12);
    QVERIFY((f.axes.col(1) - Vec3::UnitY()).norm() < 1e-12);
    QVERIFY(f.axes.col(2).dot(Vec3(0.3, 0, 1).normalized()) > 0.99); // z as close to the hint
    const Vec3 p(7, -4, 11);
    QVERIFY((f.toWorld(f.toLocal(p)) - p).norm() < 1e-12);
  }

  void aCapsuleIsExact() {
    RoundCone c;
    c.a = Vec3(0, 0, 0);
    c.b = Vec3(0, 100, 0);
    c.ra = c.rb = 20.0;
    QVERIFY(near(c.distance(Vec3(50, 40, 0)), 30.0));      // beside the segment
    QVERIFY(near(c.distance(Vec3(0, 130, 0)), 10.0));      // past the end cap
    QVERIFY(near(c.distance(Vec3(0, 50, 5)), -15.0));      // inside
    QVERIFY(near(c.distance(Vec3(20, 70, 0)), 0.0));       // on the surface
  }

  void aSphereAsAnEllipsoid() {
    Ellipsoid e;
    e.frame.origin = Vec3(10, 0, 0);
    e.radii = Vec3::Constant(40.0);
    QVERIFY(near(e.distance(Vec3(50, 0, 0)), 0.0, 1e-9));  // exact on the surface
    QVERIFY(e.distance(Vec3(10, 5, 0)) < 0.0);
    QVERIFY(std::abs(e.distance(Vec3(10, 80, 0)) - 40.0) < 4.0); // close to metric near it
  }

  void aCylinderAsASweptSection() {
    for (const double q : {0.0, 1.0}) {
      const SweptSection s = cylinder(q);
      QVERIFY(near(s.distance(Vec3(50, 50, 0)), 0.0));
      QVERIFY(near(s.distance(Vec3(80, 50, 0)), 30.0)); // (g - 1) / |grad g| on an axis
      QVERIFY(near(s.distance(Vec3(0, 50, 0)), -50.0)); // the axis: the half width inside
      QVERIFY(near(s.normalisedRadius(Vec3(0, 50, 50)), 1.0));
      QVERIFY(s.distance(Vec3(0, 120, 0)) > 0.0);       // past the flat end
    }
    // A square section reaches further into the corner than the round one.
    QVERIFY(cylinder(1.0).distance(Vec3(40, 50, 40)) < cylinder(0.0).distance(Vec3(40, 50, 40)));
  }

  void primitivesLieInsideTheirBounds() {
    RoundCone c;
    c.b = Vec3(30, 80, 10);
    c.ra = 12;
    c.rb = 5;
    Ellipsoid e;
    e.frame = Frame::fromYZ(Vec3(5, 5, 5), Vec3(1, 1, 0), Vec3(0, 0, 1));
    e.radii = Vec3(10, 30, 20);
    const SweptSection s = cylinder(0.5);
    const Box boxes[] = {c.bounds(), e.bounds(), s.bounds()};
    for (int x = -100; x <= 100; x += 5)
      for (int y = -100; y <= 150; y += 5)
        for (int z = -100; z <= 100; z += 5) {
          const Vec3 p(x, y, z);
          const double d[] = {c.distance(p), e.distance(p), s.distance(p)};
          for (int k = 0; k < 3; ++k)
            if (d[k] < 0.0) QVERIFY2(boxes[k].distance(p) == 0.0, qPrintable(QString("primitive %1").arg(k)));
        }
    Box b;
    b.extend(Vec3(0, 0, 0));
    b.extend(Vec3(10, 10, 10));
    QCOMPARE(b.distance(Vec3(5, 5, 5)), 0.0);
    QVERIFY(near(b.distance(Vec3(13, 14, 5)), 5.0));
  }
};

QTEST_APPLESS_MAIN(SynthSdfPrimitivesTest)
#include "SynthSdfPrimitivesTest.moc"
