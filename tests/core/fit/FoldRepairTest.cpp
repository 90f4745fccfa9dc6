#include "core/fit/FoldRepair.h"

#include "core/mesh/AnalyticShapes.h"
#include "core/mesh/MeshIntersections.h"

#include <QtTest>

using namespace mensura;

namespace {
// A cylinder of radius 100 mm, y = 0 to 1000, rings every 12.5 mm; ring k's vertices are
// k * kSegments ... + kSegments - 1.
constexpr int kSegments = 48;
constexpr int kRings = 81;

int ringOf(Eigen::Index v) {
  return v < kSegments * kRings ? int(v) / kSegments : -1; // -1: a cap's centre
}
} // namespace

class FoldRepairTest : public QObject {
  Q_OBJECT
private slots:
  void aPleatIsTakenOutAndTheSmoothStepStays() {
    const TriangleMesh mesh = cappedCylinder(100.0, 1000.0, kSegments, kRings);
    const MeshTopology topology(mesh.faces);
    // The step: the whole body 30 mm forwards, and ring 40 20 mm down, past rings 39 and 38:
    // a pleat whose triangles cut their neighbours'.
    Vertices after = mesh.vertices;
    after.col(2).array() += 30.0;
    for (int j = 0; j < kSegments; ++j) after(40 * kSegments + j, 1) -= 20.0;
    QVERIFY(!intersectingTriangles(after, mesh.faces).empty());

    Vertices repaired = after;
    QVERIFY(repairFolds(mesh.vertices, repaired, mesh.faces, topology));
    QVERIFY(intersectingTriangles(repaired, mesh.faces).empty());
    for (Eigen::Index v = 0; v < repaired.rows(); ++v) {
      const int ring = ringOf(v);
      // Beyond the widest region (16 rings from the fold's corners), exactly the step.
      if (ring < 0 || std::abs(ring - 40) > 18) QCOMPARE(repaired.row(v), after.row(v));
      // Inside it the smoothest step that agrees with the one around it: the translation,
      // which is smooth, stays; the pleat, which the step around it does not share, goes.
      else {
        QVERIFY(std::abs(repaired(v, 2) - after(v, 2)) < 1e-6);
        QVERIFY(std::abs(repaired(v, 1) - mesh.vertices(v, 1)) < 1e-6);
      }
    }
  }

  void aStepWithoutFoldsIsLeftAlone() {
    const TriangleMesh mesh = cappedCylinder(100.0, 1000.0, kSegments, kRings);
    const MeshTopology topology(mesh.faces);
    Vertices after = 1.1 * mesh.vertices;
    const Vertices step = after;
    QVERIFY(repairFolds(mesh.vertices, after, mesh.faces, topology));
    QCOMPARE(after, step);
  }
};

QTEST_APPLESS_MAIN(FoldRepairTest)
#include "FoldRepairTest.moc"
