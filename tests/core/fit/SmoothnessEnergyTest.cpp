#include "core/fit/SmoothnessEnergy.h"

#include "FitTestSupport.h"
#include "core/fit/SmoothnessSolver.h"

#include <QtTest>

using namespace mensura;

namespace {
Vertices randomDisplacement(Eigen::Index rows, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 2.0);
  Vertices d(rows, 3);
  for (Eigen::Index i = 0; i < d.size(); ++i)
    d.data()[i] = normal(rng);
  return d;
}
} // namespace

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

  void solverPreconditionsTheShiftedSystem() {
    const TriangleMesh mesh = bodySizedTestMesh(1500);
    const SmoothnessEnergy es{MeshTopology(mesh.faces)};
    const SmoothnessSolver solver(es);
    const Vertices b = randomDisplacement(mesh.vertexCount(), 4);
    Vertices x;
    solver.solve(b, x);
    Eigen::SparseMatrix<double> f = 4.0 * es.laplacian();
    for (int i = 0; i < f.rows(); ++i)
      f.coeffRef(i, i) += SmoothnessSolver::shift;
    const Eigen::MatrixXd residual = f * Eigen::MatrixXd(x) - Eigen::MatrixXd(b);
    // The factor is kept in float: a preconditioner, not an exact solve (measured: 0.7 %).
    QVERIFY(residual.cwiseAbs().maxCoeff() < 2e-2 * Eigen::MatrixXd(b).cwiseAbs().maxCoeff());
    // What conjugate gradients need of it: symmetric and positive definite.
    const Vertices c = randomDisplacement(mesh.vertexCount(), 5);
    Vertices y;
    solver.solve(c, y);
    const double bSc = (b.array() * y.array()).sum(), cSb = (c.array() * x.array()).sum();
    QVERIFY2(std::abs(bSc - cSb) <= 1e-9 * std::abs(bSc), qPrintable(QString::number(bSc - cSb)));
    QVERIFY((b.array() * x.array()).sum() > 0.0 && (c.array() * y.array()).sum() > 0.0);
    Vertices again = b; // b and x may be the same matrix
    solver.solve(again, again);
    QVERIFY(again == x);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, solver.solve(Vertices(3, 3), x));
  }
};

QTEST_APPLESS_MAIN(SmoothnessEnergyTest)
#include "SmoothnessEnergyTest.moc"
