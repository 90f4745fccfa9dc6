#include "core/model/Roughness.h"

#include "core/mesh/AnalyticShapes.h"

#include <Eigen/Geometry>
#include <QtTest>

using namespace mensura;

class RoughnessTest : public QObject {
  Q_OBJECT
private slots:
  void tetrahedronHasItsKnownEnergy() {
    // Every vertex's one-ring is the other three: p_i - mean = 4/3 (p_i - centroid).
    Vertices v(4, 3);
    v << 0, 0, 0, 10, 0, 0, 0, 20, 0, 0, 0, 30;
    Faces f(4, 3);
    f << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
    const Eigen::RowVector3d c = v.colwise().mean();
    double expected = 0.0;
    for (int i = 0; i < 4; ++i)
      expected += 16.0 / 9.0 * (v.row(i) - c).squaredNorm();
    QVERIFY(std::abs(laplacianEnergy(MeshTopology(f), v) - expected) < 1e-9 * expected);
  }

  void flatRegularGridIsSmoothInside() {
    // Interior vertices of the grid are the mean of their six neighbours: only the border
    // contributes, so adding a vertical bump in the middle raises the energy.
    const TriangleMesh grid = flatGrid(6, 6, 10.0);
    const MeshTopology topology(grid.faces);
    const double flat = laplacianEnergy(topology, grid.vertices);
    Vertices bumped = grid.vertices;
    bumped(3 * 7 + 3, 2) = 5.0;
    const double bump = laplacianEnergy(topology, bumped);
    // The bump vertex contributes 25, each of its 6 neighbours (5/6)^2... i.e. (5/6)^2 * 6.
    QVERIFY(std::abs(bump - flat - (25.0 + 6.0 * 25.0 / 36.0)) < 1e-9);
  }

  void invariantToRigidMotionAndQuadraticInScale() {
    const TriangleMesh sphere = uvSphere(100.0, 24, 12);
    const MeshTopology topology(sphere.faces);
    const double e = laplacianEnergy(topology, sphere.vertices);
    const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
    Vertices moved = (sphere.vertices * r.transpose()).rowwise() + Eigen::RowVector3d(5, -3, 8);
    QVERIFY(std::abs(laplacianEnergy(topology, moved) - e) < 1e-9 * e);
    QVERIFY(std::abs(laplacianEnergy(topology, 2.0 * sphere.vertices) - 4.0 * e) < 1e-9 * e);
  }

  void refusesAWrongVertexCount() {
    const TriangleMesh sphere = uvSphere(100.0, 8, 4);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             laplacianEnergy(MeshTopology(sphere.faces), Vertices(3, 3)));
  }
};

QTEST_APPLESS_MAIN(RoughnessTest)
#include "RoughnessTest.moc"
