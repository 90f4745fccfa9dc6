#include "render/MeasurementOverlay.h"

#include "core/mesh/AnalyticShapes.h"
#include "render/SurfaceDifference.h"

#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkPolyData.h>

#include <QtTest>

using namespace mensura;
using namespace mensura::render;

namespace {
constexpr int segments = 32, rings = 9;
const TriangleMesh& cylinder() {
  static const TriangleMesh mesh = cappedCylinder(100.0, 1600.0, segments, rings);
  return mesh;
}
int vertex(int ring, int j) {
  return ring * segments + j;
}

// The ring at mid height as a closed loop of vertex-to-vertex segments.
Linearisation ringLoop(int ring) {
  Linearisation l;
  for (int j = 0; j < segments; ++j)
    l.segments.push_back(
        {{vertex(ring, j), vertex(ring, j), 0.0},
         {vertex(ring, (j + 1) % segments), vertex(ring, (j + 1) % segments), 0.0}});
  return l;
}
} // namespace

class MeasurementOverlayTest : public QObject {
  Q_OBJECT
private slots:
  void segmentsAreLiftedOffTheSurface() {
    const Vertices normals = vertexNormals(cylinder().vertices, cylinder().faces);
    const auto pieces = overlayPieces({{7, ringLoop(4), 0.2}}, cylinder().vertices, normals,
                                      Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 3.0);
    QCOMPARE(int(pieces.size()), segments);
    for (const OverlayPiece& p : pieces) {
      QCOMPARE(p.measurement, 7);
      QCOMPARE(p.colour, errorColour(0.2));
      const double radius = std::hypot(p.from.x(), p.from.z());
      QVERIFY2(std::abs(radius - 103.0) < 1e-6, qPrintable(QString::number(radius)));
      QCOMPARE(p.from.y(), 800.0);
    }
  }
  void surfacePointsInterpolate() {
    // Half way along the edge between two ring vertices.
    Linearisation l;
    l.segments.push_back({{vertex(4, 0), vertex(4, 1), 0.5}, {vertex(5, 0), vertex(5, 1), 0.5}});
    const Vertices normals = vertexNormals(cylinder().vertices, cylinder().faces);
    const auto pieces = overlayPieces({{0, l, std::nullopt}}, cylinder().vertices, normals,
                                      Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 0.0);
    QCOMPARE(int(pieces.size()), 1);
    const Eigen::Vector3d expected =
        0.5 *
        (cylinder().vertices.row(vertex(4, 0)) + cylinder().vertices.row(vertex(4, 1))).transpose();
    QVERIFY((pieces[0].from - expected).norm() < 1e-9);
    QCOMPARE(pieces[0].colour, neutralOverlayColour);
  }
  void heightStandsInFrontOfTheBody() {
    Linearisation l;
    l.axis = Eigen::Vector3d::UnitY();
    const int top = vertex(rings - 1, 3), floor = vertex(0, 3);
    l.segments.push_back({{floor, floor, 0.0}, {top, top, 0.0}}); // either order
    const Vertices normals = vertexNormals(cylinder().vertices, cylinder().faces);
    const auto pieces = overlayPieces({{2, l, 15.0}}, cylinder().vertices, normals,
                                      Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 2.0);
    QCOMPARE(int(pieces.size()), 2); // the rod and the tick to the landmark
    const OverlayPiece& rod = pieces[0];
    QVERIFY(std::abs((rod.from - rod.to).norm() - 1600.0) < 1e-9);
    QVERIFY(std::abs(rod.from.x() - rod.to.x()) < 1e-12 &&
            std::abs(rod.from.z() - rod.to.z()) < 1e-12);
    QVERIFY(rod.from.z() > 100.0);  // in front of the body (max z = 100)
    QVERIFY(rod.from.x() < -100.0); // beside its right side (-x for a body facing +z)
    QCOMPARE(rod.from.y(), 1600.0);
    QCOMPARE(pieces[1].to, rod.from);
    QCOMPARE(rod.colour, errorColour(15.0));
  }
  void polyDataCarriesColoursAndIds() {
    const Vertices normals = vertexNormals(cylinder().vertices, cylinder().faces);
    const auto pieces =
        overlayPieces({{1, ringLoop(2), 0.0}, {5, ringLoop(6), 30.0}}, cylinder().vertices, normals,
                      Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 1.0);
    const auto all = overlayPolyData(pieces);
    QCOMPARE(all->GetNumberOfLines(), vtkIdType(2 * segments));
    const auto one = overlayPolyData(pieces, 5);
    QCOMPARE(one->GetNumberOfLines(), vtkIdType(segments));
    auto* ids = vtkIntArray::SafeDownCast(one->GetCellData()->GetArray("measurement"));
    QVERIFY(ids);
    QCOMPARE(ids->GetValue(0), 5);
    QCOMPARE(one->GetCellData()->GetScalars()->GetNumberOfComponents(), 3);
  }
  void outOfRangePointsAreSkipped() {
    Linearisation l;
    l.segments.push_back({{0, 0, 0.0}, {999999, 999999, 0.0}});
    const Vertices normals = vertexNormals(cylinder().vertices, cylinder().faces);
    QVERIFY(overlayPieces({{0, l, 0.0}}, cylinder().vertices, normals, Eigen::Vector3d::UnitY(),
                          Eigen::Vector3d::UnitZ(), 1.0)
                .empty());
  }
};

QTEST_APPLESS_MAIN(MeasurementOverlayTest)
#include "MeasurementOverlayTest.moc"
