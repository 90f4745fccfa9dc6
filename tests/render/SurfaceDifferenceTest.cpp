#include "render/SurfaceDifference.h"

#include "core/mesh/AnalyticShapes.h"

#include <QtTest>

using namespace mensura;
using namespace mensura::render;

class SurfaceDifferenceTest : public QObject {
  Q_OBJECT
private slots:
  void sphereNormalsPointOutwards() {
    const TriangleMesh sphere = uvSphere(100.0, 48, 24);
    const Vertices n = vertexNormals(sphere.vertices, sphere.faces);
    for (int i = 0; i < sphere.vertexCount(); ++i) {
      QVERIFY(std::abs(n.row(i).norm() - 1.0) < 1e-12);
      // On a sphere the outward normal is the radial direction.
      QVERIFY(n.row(i).dot(sphere.vertices.row(i).normalized()) > 0.995);
    }
  }
  void inflatedSphereIsOutsideByTheRadiusChange() {
    const TriangleMesh sphere = uvSphere(100.0, 48, 24);
    const Vertices grown = sphere.vertices * 1.05;
    const Eigen::VectorXd d = signedDistance(grown, sphere.vertices, sphere.faces);
    QCOMPARE(d.size(), Eigen::Index(sphere.vertexCount()));
    for (const double v : d)
      QVERIFY2(std::abs(v - 5.0) < 0.03, qPrintable(QString::number(v)));
    const Eigen::VectorXd shrunk =
        signedDistance(sphere.vertices * 0.9, sphere.vertices, sphere.faces);
    for (const double v : shrunk)
      QVERIFY(std::abs(v + 10.0) < 0.06);
  }
  void tangentialSlideIsNoDistance() {
    // A flat grid slid within its plane has not moved off the reference surface.
    const TriangleMesh grid = flatGrid(10, 10, 5.0);
    Vertices slid = grid.vertices;
    slid.col(0).array() += 3.0;
    const Eigen::VectorXd d = signedDistance(slid, grid.vertices, grid.faces);
    QVERIFY(d.cwiseAbs().maxCoeff() < 1e-12);
    slid.col(2).array() += 2.0; // now lifted along the normal +Z
    QVERIFY((signedDistance(slid, grid.vertices, grid.faces).array() - 2.0).abs().maxCoeff() <
            1e-12);
  }
  void otherTopologyIsRefused() {
    const TriangleMesh a = uvSphere(100.0, 16, 8), b = uvSphere(100.0, 18, 8);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             signedDistance(b.vertices, a.vertices, a.faces));
    Faces bad = a.faces;
    bad(0, 1) = 100000;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, vertexNormals(a.vertices, bad));
  }
};

QTEST_APPLESS_MAIN(SurfaceDifferenceTest)
#include "SurfaceDifferenceTest.moc"
