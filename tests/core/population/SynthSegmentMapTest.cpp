// synth::SegmentMap, how one segment of the synthetic template moves to a subject: the identity
// pose moves nothing, a uniform scale scales the section about its centre line and the length
// about s = 0, the axial map is piecewise linear through its anchors (extended past the ends),
// a moved frame carries the point along, and a point on the core surface lands on the scaled
// surface.
#include "core/population/synthetic/SegmentMap.h"

#include <QtTest>

#include <cmath>

using namespace mensura::synth;

namespace {
// A round section of radius 50 along y from 0 to 100.
SweptSection cylinder() {
  SweptSection s;
  s.s0 = 0.0;
  s.s1 = 100.0;
  s.table = Profiles<6>({0.0, 100.0}, {{50, 50, 50, 0, 0, 0}, {50, 50, 50, 0, 0, 0}});
  return s;
}

bool same(const Vec3& a, const Vec3& b) { return (a - b).norm() < 1e-9; }
} // namespace

class SynthSegmentMapTest : public QObject {
  Q_OBJECT
private slots:
  void theIdentityPoseMovesNothing() {
    const SweptSection core = cylinder();
    const SegmentMap map(core, SegmentPose::identity(core));
    for (const Vec3& p : {Vec3(50, 20, 0), Vec3(-10, 70, 30), Vec3(0, 130, -60)})
      QVERIFY(same(map(p), p));
  }

  void aUniformScaleScalesSectionAndLength() {
    const SweptSection core = cylinder();
    SegmentPose pose = SegmentPose::identity(core);
    pose.setUniformScale(1.2, 1.5);
    const SegmentMap map(core, pose);
    QVERIFY(same(map(Vec3(50, 40, 0)), Vec3(60, 60, 0)));    // the surface point, on the scaled one
    QVERIFY(same(map(Vec3(0, 40, -50)), Vec3(0, 60, -60)));  // behind: the back depth factor
    QCOMPARE(map.axial(100.0), 150.0);
    QCOMPARE(map.axial(120.0), 180.0);                       // the end piece extended
  }

  void theAxialMapIsPiecewiseLinear() {
    const SweptSection core = cylinder();
    SegmentPose pose = SegmentPose::identity(core);
    pose.axial = {{0.0, 0.0}, {40.0, 60.0}, {100.0, 90.0}};
    const SegmentMap map(core, pose);
    QCOMPARE(map.axial(20.0), 30.0);   // slope 1.5 below the middle anchor
    QCOMPARE(map.axial(40.0), 60.0);
    QCOMPARE(map.axial(70.0), 75.0);   // slope 0.5 above it
    QCOMPARE(map.axial(-10.0), -15.0); // the first piece extended
  }

  void aMovedFrameCarriesThePoint() {
    const SweptSection core = cylinder();
    SegmentPose pose = SegmentPose::identity(core);
    pose.frame = Frame::fromYZ(Vec3(100, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 1)); // lying along x
    const SegmentMap map(core, pose);
    // Template local (50, 20, 0): lateral 50, axial 20 -> world origin + 20 x + 50 (lateral).
    const Vec3 moved = map(Vec3(50, 20, 0));
    QVERIFY(same(moved, pose.frame.toWorld(Vec3(50, 20, 0))));
    QVERIFY(std::abs((moved - Vec3(100, 0, 0)).norm() - std::hypot(50.0, 20.0)) < 1e-9);
  }
};

QTEST_APPLESS_MAIN(SynthSegmentMapTest)
#include "SynthSegmentMapTest.moc"
