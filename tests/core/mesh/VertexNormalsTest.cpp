// Vertex and face normals against shapes whose normals are known: a flat grid (+Z everywhere),
// a sphere (radial, up to the facetting), an axis-aligned box (each face its axis), and the
// vertices no triangle gives a direction to.
#include "core/mesh/VertexNormals.h"

#include "core/mesh/AnalyticShapes.h"

#include <QtTest>

#include <cmath>

using namespace mensura;

class VertexNormalsTest : public QObject {
  Q_OBJECT

private slots:
  void flatGridPointsAlongZ() {
    const TriangleMesh grid = flatGrid(4, 3, 10.0);
    const Vertices n = vertexNormals(grid);
    QCOMPARE(n.rows(), Eigen::Index(grid.vertexCount()));
    for (Eigen::Index i = 0; i < n.rows(); ++i)
      QCOMPARE(Eigen::RowVector3d(n.row(i)), Eigen::RowVector3d(0, 0, 1));
    const Vertices f = faceNormals(grid);
    QCOMPARE(f.rows(), Eigen::Index(grid.faceCount()));
    for (Eigen::Index t = 0; t < f.rows(); ++t)
      QCOMPARE(Eigen::RowVector3d(f.row(t)), Eigen::RowVector3d(0, 0, 1));
  }

  void sphereNormalsAreRadial() {
    const TriangleMesh sphere = uvSphere(250.0, 48, 24);
    const Vertices n = vertexNormals(sphere);
    double worst = 0.0;
    for (Eigen::Index i = 0; i < n.rows(); ++i) {
      QVERIFY(std::abs(n.row(i).norm() - 1.0) < 1e-12);
      const Eigen::RowVector3d radial = sphere.vertices.row(i).normalized();
      worst = std::max(worst, std::acos(std::clamp(n.row(i).dot(radial), -1.0, 1.0)));
    }
    // Facets of 7.5 degrees: the area-weighted mean is within a quarter of that (the bands
    // above and below a ring differ in area, which tilts it; measured 1.27 degrees).
    QVERIFY2(worst < 0.25 * 7.5 * M_PI / 180.0, qPrintable(QString::number(worst * 180 / M_PI)));
  }

  void boxFacesPointOutwardAlongTheirAxes() {
    const TriangleMesh b = box({30, 20, 10}, 2);
    const Vertices f = faceNormals(b);
    const Eigen::RowVector3d centre(15, 10, 5);
    for (Eigen::Index t = 0; t < f.rows(); ++t) {
      QCOMPARE(f.row(t).cwiseAbs().maxCoeff(), 1.0);
      QCOMPARE(f.row(t).cwiseAbs().sum(), 1.0);
      const Eigen::RowVector3d middle = (b.vertices.row(b.faces(t, 0)) +
                                         b.vertices.row(b.faces(t, 1)) +
                                         b.vertices.row(b.faces(t, 2))) / 3.0;
      QVERIFY(f.row(t).dot(middle - centre) > 0);
    }
    // A corner vertex sees three faces: its normal leans out along the diagonal.
    const Vertices n = vertexNormals(b);
    for (Eigen::Index i = 0; i < n.rows(); ++i) {
      QVERIFY(std::abs(n.row(i).norm() - 1.0) < 1e-12);
      QVERIFY(n.row(i).dot(b.vertices.row(i) - centre) > 0);
    }
  }

  void unusedAndDegenerateVerticesGetZero() {
    TriangleMesh m;
    m.vertices.resize(6, 3);
    m.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5, 2, 0, 0, 4, 0, 0;
    m.faces.resize(2, 3);
    m.faces << 0, 1, 2, // +Z
        1, 4, 5;        // collinear: no direction
    const Vertices n = vertexNormals(m);
    QCOMPARE(Eigen::RowVector3d(n.row(0)), Eigen::RowVector3d(0, 0, 1));
    QCOMPARE(Eigen::RowVector3d(n.row(1)), Eigen::RowVector3d(0, 0, 1));
    QCOMPARE(Eigen::RowVector3d(n.row(3)), Eigen::RowVector3d(0, 0, 0)); // unused
    QCOMPARE(Eigen::RowVector3d(n.row(4)), Eigen::RowVector3d(0, 0, 0)); // degenerate only
    QCOMPARE(Eigen::RowVector3d(faceNormals(m).row(1)), Eigen::RowVector3d(0, 0, 0));
  }
};

QTEST_APPLESS_MAIN(VertexNormalsTest)
#include "VertexNormalsTest.moc"
