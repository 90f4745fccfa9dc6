// The shared GPLVM's covariance function: squared distances, K's entries against the formula
// worked by hand, K symmetric positive definite, cross() equal to K's off-diagonal columns, and
// the parameters round-tripping through their logarithms.
#include "core/eval/RbfBiasWhiteKernel.h"

#include <Eigen/Cholesky>
#include <QtTest>

#include <cmath>

using namespace mensura::eval;

namespace {
// Three latent points in the plane: (0, 0), (3, 4) and (1, 0).
Eigen::MatrixXd points() {
  Eigen::MatrixXd x(3, 2);
  x << 0, 0, 3, 4, 1, 0;
  return x;
}

RbfBiasWhiteKernel kernel() {
  return RbfBiasWhiteKernel::fromVector(
      Eigen::Vector4d(std::log(2.0), std::log(0.5), std::log(0.3), std::log(0.01)));
}
} // namespace

class RbfBiasWhiteKernelTest : public QObject {
  Q_OBJECT
private slots:
  void squaredDistancesOfThePoints() {
    const Eigen::MatrixXd d = squaredDistances(points());
    Eigen::Matrix3d expected;
    expected << 0, 25, 1, 25, 0, 20, 1, 20, 0;
    QVERIFY((d - expected).cwiseAbs().maxCoeff() < 1e-12);
  }

  void covarianceFollowsTheFormula() {
    const RbfBiasWhiteKernel k = kernel();
    QVERIFY(std::abs(k.variance() - 2.0) < 1e-12);
    QVERIFY(std::abs(k.noise() - (0.01 + RbfBiasWhiteKernel::noiseFloor)) < 1e-12);
    const Eigen::MatrixXd c = k.covariance(points());
    // k(x, x') = 2 exp(-0.5 / 2 |x - x'|^2) + 0.3, plus the noise on the diagonal.
    QVERIFY(std::abs(c(0, 1) - (2.0 * std::exp(-0.25 * 25.0) + 0.3)) < 1e-12);
    QVERIFY(std::abs(c(0, 2) - (2.0 * std::exp(-0.25 * 1.0) + 0.3)) < 1e-12);
    QVERIFY(std::abs(c(1, 1) - k.selfCovariance()) < 1e-12);
    QVERIFY((c - c.transpose()).cwiseAbs().maxCoeff() == 0.0);
    QCOMPARE(Eigen::LLT<Eigen::MatrixXd>(c).info(), Eigen::Success);
    // The RBF part alone is K without bias and noise.
    const Eigen::MatrixXd r = k.rbf(points());
    QVERIFY(std::abs(r(1, 2) + 0.3 - c(1, 2)) < 1e-12);
    QVERIFY(std::abs(r(0, 0) - 2.0) < 1e-12);
  }

  void crossIsACovarianceColumnWithoutNoise() {
    const RbfBiasWhiteKernel k = kernel();
    const Eigen::MatrixXd x = points();
    const Eigen::MatrixXd c = k.covariance(x);
    const Eigen::VectorXd kx = k.cross(x.row(2).transpose(), x);
    QVERIFY(std::abs(kx(0) - c(0, 2)) < 1e-12);
    QVERIFY(std::abs(kx(1) - c(1, 2)) < 1e-12);
    QVERIFY(std::abs(kx(2) - (c(2, 2) - k.noise())) < 1e-12);
  }

  void parametersRoundTrip() {
    const Eigen::Vector4d v(0.1, -0.2, 0.3, -0.4);
    QCOMPARE(RbfBiasWhiteKernel::fromVector(v).vector(), v);
  }
};

QTEST_APPLESS_MAIN(RbfBiasWhiteKernelTest)
#include "RbfBiasWhiteKernelTest.moc"
