// Boundary manikins: a family of known size whose every body lies on the coverage ellipsoid
// (Mahalanobis distance r), centred on the mean, extreme along the principal axes; in one
// dimension the two ends are the coverage's central-interval quantiles of a normal.
#include "core/model/BoundaryManikins.h"

#include <Eigen/Cholesky>
#include <QtTest>

#include <cmath>

using namespace mensura;

namespace {
// Stature, chest, waist, hip of ANSUR II women: SDs and correlations rounded from the table.
void keyMeasurements(Eigen::VectorXd& mean, Eigen::MatrixXd& covariance) {
  mean = Eigen::Vector4d(1628.5, 946.9, 860.9, 1021.3);
  const Eigen::Vector4d sd(64.2, 82.7, 99.9, 75.9);
  Eigen::Matrix4d r;
  r << 1, 0.3, 0.25, 0.4, 0.3, 1, 0.85, 0.8, 0.25, 0.85, 1, 0.85, 0.4, 0.8, 0.85, 1;
  covariance = sd.asDiagonal() * r * sd.asDiagonal();
}
} // namespace

class BoundaryManikinsTest : public QObject {
  Q_OBJECT
private slots:
  void familiesOfKnownSizeOnTheEllipsoid_data() {
    QTest::addColumn<int>("layout");
    QTest::addColumn<int>("bodies");
    QTest::newRow("axis ends") << int(ManikinLayout::AxisEnds) << 8;
    QTest::newRow("corners") << int(ManikinLayout::Corners) << 16;
  }
  void familiesOfKnownSizeOnTheEllipsoid() {
    QFETCH(int, layout);
    QFETCH(int, bodies);
    Eigen::VectorXd mean;
    Eigen::MatrixXd covariance;
    keyMeasurements(mean, covariance);
    const ManikinFamily f = boundaryManikins(mean, covariance, 0.95, ManikinLayout(layout));
    QCOMPARE(int(f.values.rows()), bodies);
    QCOMPARE(int(f.names.size()), bodies);
    QVERIFY(std::abs(f.radius - std::sqrt(9.4877)) < 1e-3); // chi-squared(4) at 95 %
    const Eigen::LLT<Eigen::MatrixXd> llt(covariance);
    for (int b = 0; b < bodies; ++b) {
      const Eigen::VectorXd d = f.values.row(b).transpose() - mean;
      const double mahalanobis = std::sqrt(d.dot(llt.solve(d)));
      QVERIFY2(std::abs(mahalanobis - f.radius) < 1e-9, qPrintable(QString::number(mahalanobis)));
    }
    // Symmetric about the mean.
    QVERIFY((f.values.colwise().mean().transpose() - mean).norm() < 1e-9);
  }

  void axisEndsAreTheExtremesOfTheFirstAxis() {
    Eigen::VectorXd mean;
    Eigen::MatrixXd covariance;
    keyMeasurements(mean, covariance);
    const ManikinFamily f = boundaryManikins(mean, covariance, 0.90, ManikinLayout::AxisEnds);
    // The first axis carries the most variance: its ends are the farthest apart in mm.
    const double first = (f.values.row(0) - f.values.row(1)).norm();
    for (int i = 1; i < 4; ++i)
      QVERIFY(first >= (f.values.row(2 * i) - f.values.row(2 * i + 1)).norm());
    QCOMPARE(f.names[0], std::string("axis 1 +"));
    QCOMPARE(f.names[1], std::string("axis 1 -"));
  }

  void oneMeasurementGivesTheCentralInterval() {
    const Eigen::VectorXd mean = Eigen::VectorXd::Constant(1, 1756.0);
    const Eigen::MatrixXd variance = Eigen::MatrixXd::Constant(1, 1, 68.6 * 68.6);
    const ManikinFamily f = boundaryManikins(mean, variance, 0.95, ManikinLayout::AxisEnds);
    QCOMPARE(int(f.values.rows()), 2);
    // 1.95996 SD either side: P2.5 and P97.5.
    QVERIFY(std::abs(f.values.maxCoeff() - (1756.0 + 1.959964 * 68.6)) < 1e-3);
    QVERIFY(std::abs(f.values.minCoeff() - (1756.0 - 1.959964 * 68.6)) < 1e-3);
    const ManikinFamily c = boundaryManikins(mean, variance, 0.95, ManikinLayout::Corners);
    QCOMPARE(c.values.minCoeff(), f.values.minCoeff()); // in 1 D corners and ends coincide
  }

  void badInputIsRefused() {
    Eigen::VectorXd mean;
    Eigen::MatrixXd covariance;
    keyMeasurements(mean, covariance);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, boundaryManikins(mean, covariance, 1.0, ManikinLayout::AxisEnds));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, boundaryManikins(mean, Eigen::MatrixXd::Zero(4, 4), 0.9, ManikinLayout::AxisEnds));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, boundaryManikins(Eigen::VectorXd(), Eigen::MatrixXd(), 0.9, ManikinLayout::AxisEnds));
  }
};

QTEST_APPLESS_MAIN(BoundaryManikinsTest)
#include "BoundaryManikinsTest.moc"
