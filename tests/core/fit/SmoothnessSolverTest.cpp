#include "core/fit/SmoothnessSolver.h"

#include "FitTestSupport.h"

#include <QtTest>

using namespace mensura;
using test::randomDisplacement;

class SmoothnessSolverTest : public QObject {
  Q_OBJECT
private slots:
  void preconditionsTheShiftedSystem() {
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

QTEST_APPLESS_MAIN(SmoothnessSolverTest)
#include "SmoothnessSolverTest.moc"
