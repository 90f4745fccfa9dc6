#include "core/fit/SmoothnessEnergy.h"

#include "FitTestSupport.h"

#include <QtTest>

using namespace mensura;
using test::randomDisplacement;

class SmoothnessEnergyTest : public QObject {
  Q_OBJECT
private slots:
  void isThePapersDoubleSum() {
    const TriangleMesh mesh = uvSphere(100.0, 16, 8);
    const MeshTopology topology(mesh.faces);
    const SmoothnessEnergy es(topology);
    const Vertices d = randomDisplacement(mesh.vertexCount(), 1);
    double expected = 0.0; // sum_i sum_{j in N(i)} |D_i - D_j|^2, literally
    for (int i = 0; i < topology.vertexCount(); ++i)
      for (const int j : topology.neighbours(i))
        expected += (d.row(i) - d.row(j)).squaredNorm();
    QVERIFY(std::abs(es.value(d) - expected) < 1e-10 * expected);
    const Eigen::SparseMatrix<double> l = es.laplacian();
    const Eigen::MatrixXd ld = l * Eigen::MatrixXd(d);
    QVERIFY(std::abs(2.0 * (Eigen::MatrixXd(d).cwiseProduct(ld)).sum() - expected) <
            1e-10 * expected);
  }

  void gradientAgreesWithFiniteDifferences() {
    const TriangleMesh mesh = uvSphere(100.0, 10, 6);
    const SmoothnessEnergy es{MeshTopology(mesh.faces)};
    const Vertices d = randomDisplacement(mesh.vertexCount(), 2);
    Vertices analytic;
    es.value(d, analytic);
    const Vertices numeric =
        test::numericGradient([&](const Vertices& x) { return es.value(x); }, d, 1e-5);
    QVERIFY(test::relativeDifference(analytic, numeric) < 1e-7);
  }

  void laplacianWithoutTheMatrix() {
    const TriangleMesh mesh = bodySizedTestMesh(1000);
    const SmoothnessEnergy es{MeshTopology(mesh.faces)};
    const Vertices d = randomDisplacement(mesh.vertexCount(), 3);
    Vertices ld;
    es.applyLaplacian(d, ld);
    const Eigen::MatrixXd expected = es.laplacian() * Eigen::MatrixXd(d);
    QVERIFY((Eigen::MatrixXd(ld) - expected).cwiseAbs().maxCoeff() < 1e-10);
    Vertices translation = Vertices::Zero(mesh.vertexCount(), 3);
    translation.col(1).setConstant(7.0);
    QCOMPARE(es.value(translation), 0.0); // moving everything alike costs nothing
  }
};

QTEST_APPLESS_MAIN(SmoothnessEnergyTest)
#include "SmoothnessEnergyTest.moc"
