#include "core/model/MeasurementInference.h"

#include <Eigen/Dense>
#include <QtTest>

using namespace mensura;

namespace {
// A three-measurement Gaussian with strong correlations, in mm.
MeasurementStatistics toyGaussian() {
  MeasurementStatistics s;
  s.mean = Eigen::Vector3d(1750.0, 1000.0, 900.0);
  const Eigen::Vector3d sd(70.0, 80.0, 60.0);
  Eigen::Matrix3d corr;
  corr << 1.0, 0.3, 0.5, 0.3, 1.0, 0.8, 0.5, 0.8, 1.0;
  s.covariance = sd.asDiagonal() * corr * sd.asDiagonal();
  s.min = s.mean.array() - 300.0;
  s.max = s.mean.array() + 300.0;
  return s;
}
} // namespace

class MeasurementInferenceTest : public QObject {
  Q_OBJECT
private slots:
  void statisticsOfAKnownSample() {
    Eigen::MatrixXd m(4, 2);
    m << 1, 10, 2, 20, 3, 30, 6, 0;
    const MeasurementStatistics s = measurementStatistics(m);
    QCOMPARE(s.mean(0), 3.0);
    QCOMPARE(s.mean(1), 15.0);
    QCOMPARE(s.covariance(0, 0), (4.0 + 1.0 + 0.0 + 9.0) / 3.0);
    QCOMPARE(s.covariance(0, 1), ((-2) * (-5) + (-1) * 5 + 0 * 15 + 3 * (-15)) / 3.0);
    QCOMPARE(s.covariance(1, 0), s.covariance(0, 1));
    QCOMPARE(s.min(1), 0.0);
    QCOMPARE(s.max(0), 6.0);
  }

  void conditionalMeanOfTheGaussian() {
    const MeasurementStatistics s = toyGaussian();
    // Given measurement 0 and 2, infer 1: mu_1 + S_1g S_gg^-1 (x_g - mu_g).
    const std::vector<std::optional<double>> given{1820.0, std::nullopt, 950.0};
    const InferredMeasurements out = inferMeasurements(s, given);
    Eigen::Matrix2d sgg;
    sgg << s.covariance(0, 0), s.covariance(0, 2), s.covariance(2, 0), s.covariance(2, 2);
    const Eigen::RowVector2d s1g(s.covariance(1, 0), s.covariance(1, 2));
    const Eigen::Vector2d dev(1820.0 - s.mean(0), 950.0 - s.mean(2));
    const double expected = s.mean(1) + (s1g * sgg.inverse() * dev)(0);
    QVERIFY(std::abs(out.values(1) - expected) < 1e-9);
    // Its conditional SD, sqrt(S_11 - S_1g S_gg^-1 S_g1); none for the given ones.
    const double variance = s.covariance(1, 1) - (s1g * sgg.inverse() * s1g.transpose())(0);
    QVERIFY(std::abs(out.sd(1) - std::sqrt(variance)) < 1e-9);
    QVERIFY(out.sd(1) < std::sqrt(s.covariance(1, 1))); // knowing the others narrows it
    QCOMPARE(out.sd(0), 0.0);
    QCOMPARE(out.sd(2), 0.0);
    QCOMPARE(out.values(0), 1820.0);
    QCOMPARE(out.values(2), 950.0);
    QCOMPARE(out.inferred, (std::vector<bool>{false, true, false}));
  }

  void nothingGivenIsTheMeanAndEverythingGivenIsKept() {
    const MeasurementStatistics s = toyGaussian();
    QVERIFY((inferMeasurements(s, {std::nullopt, std::nullopt, std::nullopt}).sd -
             s.covariance.diagonal().cwiseSqrt()).norm() < 1e-12); // nothing known: the SDs
    const InferredMeasurements none = inferMeasurements(s, {std::nullopt, std::nullopt, std::nullopt});
    QVERIFY((none.values - s.mean).norm() == 0.0);
    QCOMPARE(none.inferred, (std::vector<bool>{true, true, true}));
    const InferredMeasurements all = inferMeasurements(s, {1.0, 2.0, 3.0});
    QVERIFY((all.values - Eigen::Vector3d(1, 2, 3)).norm() == 0.0);
  }

  void duplicatedMeasurementsDoNotBreakIt() {
    // Measurement 1 is an exact copy of measurement 0 (left and right of a symmetric body).
    MeasurementStatistics s;
    s.mean = Eigen::Vector3d(250.0, 250.0, 1700.0);
    Eigen::Matrix3d c;
    c << 100, 100, 300, 100, 100, 300, 300, 300, 4900;
    s.covariance = c;
    s.min = s.max = s.mean;
    const InferredMeasurements out = inferMeasurements(s, {260.0, 260.0, std::nullopt});
    // Same as giving one of them: 1700 + 300 / 100 * 10.
    QVERIFY(std::abs(out.values(2) - 1730.0) < 1e-6);
    const InferredMeasurements one = inferMeasurements(s, {260.0, std::nullopt, std::nullopt});
    QVERIFY(std::abs(one.values(1) - 260.0) < 1e-9);
  }

  void copiesThatDifferByMeshNoiseDoNotAmplifyIt() {
    // Right = left + 0.05 mm +- 0.01 mm of mesh noise, uncorrelated with the rest. A person
    // given the same value on both sides is 0.05 mm off the training difference: inverting
    // that 1e-4 mm^2 variance would move stature by metres. It must move as for one side.
    MeasurementStatistics s;
    s.mean = Eigen::Vector3d(250.0, 250.05, 1700.0);
    Eigen::Matrix3d c;
    c << 100, 100, 300, 100, 100 + 1e-4, 300.01, 300, 300.01, 4900;
    s.covariance = c;
    s.min = s.max = s.mean;
    const InferredMeasurements out = inferMeasurements(s, {260.0, 260.0, std::nullopt});
    QVERIFY2(std::abs(out.values(2) - 1730.0) < 1.0, qPrintable(QString::number(out.values(2))));
  }

  void refusesAWrongSize() {
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, inferMeasurements(toyGaussian(), {1.0}));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, measurementStatistics(Eigen::MatrixXd(1, 3)));
  }
};

QTEST_APPLESS_MAIN(MeasurementInferenceTest)
#include "MeasurementInferenceTest.moc"
