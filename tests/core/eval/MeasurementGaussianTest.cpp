// The synthetic protocols' sampling against known answers: the moments of S_close draws match
// N(mu, Sigma), every S_k draw lies at Mahalanobis distance k (checked with Sigma^-1 computed
// directly), its directions are uniform on the sphere, a singular Sigma keeps draws in its range,
// and draws are positive and repeatable.
#include "core/eval/MeasurementGaussian.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <QtTest>

using namespace mensura::eval;

namespace {

// A correlated, full-rank 3 x 3 covariance of body-like lengths (mm^2).
Eigen::Matrix3d sigma3() {
  Eigen::Matrix3d l;
  l << 60.0, 0.0, 0.0, //
      25.0, 40.0, 0.0, //
      -10.0, 5.0, 20.0;
  return l * l.transpose();
}
const Eigen::Vector3d mu3(1700.0, 900.0, 400.0);

Eigen::MatrixXd covarianceOf(const Eigen::MatrixXd& rows, Eigen::VectorXd& mean) {
  mean = rows.colwise().mean().transpose();
  const Eigen::MatrixXd centred = rows.rowwise() - mean.transpose();
  return centred.transpose() * centred / double(rows.rows() - 1);
}

} // namespace

class MeasurementGaussianTest : public QObject {
  Q_OBJECT
private slots:
  void closeDrawsHaveTheMomentsOfTheGaussian() {
    const MeasurementGaussian g(mu3, sigma3());
    QCOMPARE(g.rank(), 3);
    const int n = 20000;
    const Eigen::MatrixXd x = g.sampleClose(n, 5);
    Eigen::VectorXd mean;
    const Eigen::MatrixXd cov = covarianceOf(x, mean);
    const Eigen::Matrix3d s = sigma3();
    for (int i = 0; i < 3; ++i) {
      // 5 standard errors of the mean
      QVERIFY2(std::abs(mean(i) - mu3(i)) < 5.0 * std::sqrt(s(i, i) / n),
               qPrintable(QString("mean %1: %2 vs %3").arg(i).arg(mean(i)).arg(mu3(i))));
      for (int j = 0; j < 3; ++j) // covariance entries to 5% of the diagonal scale
        QVERIFY2(std::abs(cov(i, j) - s(i, j)) < 0.05 * std::sqrt(s(i, i) * s(j, j)),
                 qPrintable(QString("cov %1 %2: %3 vs %4").arg(i).arg(j).arg(cov(i, j)).arg(s(i, j))));
    }
    // The squared Mahalanobis distance of N(mu, Sigma) draws is chi^2 with 3 degrees: mean 3.
    double d2 = 0.0;
    for (Eigen::Index i = 0; i < n; ++i)
      d2 += std::pow(g.mahalanobis(x.row(i).transpose()), 2);
    QVERIFY2(std::abs(d2 / n - 3.0) < 0.1, qPrintable(QString::number(d2 / n)));
  }

  void shellDrawsLieAtDistanceKAndAreUniform() {
    const MeasurementGaussian g(mu3, sigma3());
    const Eigen::Matrix3d inverse = sigma3().inverse();
    for (const double k : {2.0, 4.0}) {
      const int n = 5000;
      const Eigen::MatrixXd x = g.sampleShell(k, n, 11);
      Eigen::MatrixXd u(n, 3); // whitened directions: uniform on the unit sphere
      const Eigen::Matrix3d lower = sigma3().llt().matrixL();
      for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::Vector3d d = x.row(i).transpose() - mu3;
        QVERIFY(std::abs(std::sqrt(d.dot(inverse * d)) - k) < 1e-9 * k);
        QVERIFY(std::abs(g.mahalanobis(x.row(i).transpose()) - k) < 1e-9 * k);
        u.row(i) = (lower.triangularView<Eigen::Lower>().solve(d) / k).transpose();
      }
      // Uniform on S^2: mean 0, second moment I / 3 (standard error about 0.008 and 0.004).
      Eigen::VectorXd mean;
      const Eigen::MatrixXd moment = u.transpose() * u / double(n);
      covarianceOf(u, mean);
      QVERIFY2(mean.cwiseAbs().maxCoeff() < 0.04, qPrintable(QString::number(mean.norm())));
      QVERIFY2((moment - Eigen::Matrix3d::Identity() / 3.0).cwiseAbs().maxCoeff() < 0.03,
               qPrintable(QString::number((moment - Eigen::Matrix3d::Identity() / 3.0).norm())));
      // The ellipsoid's sample mean is mu (symmetric), within a few standard errors.
      const Eigen::VectorXd xm = x.colwise().mean().transpose();
      for (int i = 0; i < 3; ++i)
        QVERIFY(std::abs(xm(i) - mu3(i)) < 5.0 * k * std::sqrt(sigma3()(i, i) / 3.0 / n));
    }
  }

  void singularCovarianceKeepsDrawsInItsRange() {
    // Left and right lengths equal in every subject: Sigma has rank 2 of 3.
    Eigen::Matrix<double, 3, 2> basis;
    basis << 1.0, 0.0, 1.0, 0.0, 0.3, 1.0;
    const Eigen::Matrix2d inner = Eigen::Vector2d(400.0, 100.0).asDiagonal();
    const Eigen::Matrix3d sigma = basis * inner * basis.transpose();
    const Eigen::Vector3d mu(500.0, 500.0, 900.0);
    const MeasurementGaussian g(mu, sigma);
    QCOMPARE(g.rank(), 2);
    const Eigen::MatrixXd shell = g.sampleShell(3.0, 200, 2), close = g.sampleClose(200, 2);
    for (Eigen::Index i = 0; i < 200; ++i) {
      QVERIFY(std::abs(shell(i, 0) - shell(i, 1)) < 1e-9);
      QVERIFY(std::abs(close(i, 0) - close(i, 1)) < 1e-9);
      QVERIFY(std::abs(g.mahalanobis(shell.row(i).transpose()) - 3.0) < 1e-9);
    }
    // Pseudo-inverse distance: along the range it is the whitened length.
    QVERIFY(std::abs(g.mahalanobis(mu + Eigen::Vector3d(20.0, 20.0, 6.0)) - 1.0) < 1e-9);
  }

  void drawsArePositiveAndRepeatable() {
    // A mean of 30 mm with sd 20 mm: N(mu, Sigma) is often negative; those draws are redrawn.
    const MeasurementGaussian g(Eigen::Vector2d(30.0, 40.0),
                                Eigen::Matrix2d(Eigen::Vector2d(400.0, 400.0).asDiagonal()));
    const Eigen::MatrixXd x = g.sampleClose(500, 3);
    QVERIFY((x.array() > 0.0).all());
    QCOMPARE(g.sampleClose(50, 9), g.sampleClose(50, 9));
    QCOMPARE(g.sampleShell(1.0, 50, 9), g.sampleShell(1.0, 50, 9));
    QVERIFY(g.sampleClose(5, 9) != g.sampleClose(5, 10));
  }

  void rejectsBadInput() {
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             MeasurementGaussian(Eigen::Vector2d(1, 2), Eigen::Matrix3d::Identity()));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             MeasurementGaussian(Eigen::Vector2d(1, 2), Eigen::Matrix2d::Zero()));
    const MeasurementGaussian g(mu3, sigma3());
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, g.sampleShell(0.0, 3, 1));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, g.mahalanobis(Eigen::Vector2d(1, 2)));
  }
};

QTEST_APPLESS_MAIN(MeasurementGaussianTest)
#include "MeasurementGaussianTest.moc"
