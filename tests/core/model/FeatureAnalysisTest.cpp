#include "core/model/FeatureAnalysis.h"

#include <QtTest>

#include <random>

using namespace mensura;

namespace {
Eigen::MatrixXd randomMatrix(Eigen::Index rows, Eigen::Index cols, std::mt19937& rng,
                             double mean = 0.0, double sd = 1.0) {
  std::normal_distribution<double> normal(mean, sd);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i)
    m.data()[i] = normal(rng);
  return m;
}
} // namespace

class FeatureAnalysisTest : public QObject {
  Q_OBJECT
private slots:
  void recoversAKnownLinearMap() {
    std::mt19937 rng(11);
    const Eigen::Index n = 200, m = 4, k = 6;
    const Eigen::MatrixXd p = randomMatrix(n, m, rng, 800.0, 60.0); // measurements in mm
    const Eigen::MatrixXd c = randomMatrix(k, m, rng, 0.0, 0.02);
    const Eigen::VectorXd c0 = randomMatrix(k, 1, rng);
    const Eigen::MatrixXd z = (p * c.transpose()).rowwise() + c0.transpose();
    const FeatureAnalysis fa = fitFeatureAnalysis(p, z);
    QVERIFY(fa.ridge < 1e-6); // a well-posed problem needs (almost) no ridge
    QVERIFY((fa.coefficients.leftCols(m) - c).cwiseAbs().maxCoeff() < 1e-6);
    const Eigen::VectorXd x = p.row(3).transpose();
    QVERIFY((normalisedWeights(fa, x) - z.row(3).transpose()).norm() < 1e-6);
  }

  void noisyTargetsStillGiveTheMap() {
    std::mt19937 rng(12);
    const Eigen::Index n = 400, m = 3, k = 2;
    const Eigen::MatrixXd p = randomMatrix(n, m, rng, 500.0, 40.0);
    const Eigen::MatrixXd c = randomMatrix(k, m, rng, 0.0, 0.03);
    const Eigen::MatrixXd z = p * c.transpose() + 0.05 * randomMatrix(n, k, rng);
    const FeatureAnalysis fa = fitFeatureAnalysis(p, z);
    QVERIFY((fa.coefficients.leftCols(m) - c).cwiseAbs().maxCoeff() < 2e-3);
  }

  void eachComponentGetsItsOwnRidge() {
    // Component 0 is a function of the measurements, component 1 pure noise. With 15
    // measurements and 40 subjects least squares would "explain" ~15/40 of the noise; GCV must
    // keep component 0's fit and shrink component 1 to (nearly) its mean.
    std::mt19937 rng(16);
    const Eigen::Index n = 40, m = 15;
    const Eigen::MatrixXd p = randomMatrix(n, m, rng, 600.0, 50.0);
    Eigen::MatrixXd z(n, 2);
    z.col(0) = (p.col(0) - p.col(3)) * 0.02 + 0.01 * randomMatrix(n, 1, rng);
    z.col(1) = randomMatrix(n, 1, rng);
    const FeatureAnalysis fa = fitFeatureAnalysis(p, z);
    QCOMPARE(fa.componentRidges.size(), Eigen::Index(2));
    QVERIFY(fa.componentRidges(0) < 1e-3 * fa.componentRidges(1));
    QVERIFY(std::abs(fa.coefficients(0, 0) - 0.02) < 1e-3);
    Eigen::VectorXd fitted(n);
    for (Eigen::Index i = 0; i < n; ++i)
      fitted(i) = normalisedWeights(fa, p.row(i).transpose())(1);
    const double spread = (fitted.array() - fitted.mean()).square().mean();
    QVERIFY2(spread < 0.05, qPrintable(QString::number(spread)));
  }

  void collinearMeasurementsAreRegularised() {
    std::mt19937 rng(13);
    const Eigen::Index n = 50, k = 3;
    Eigen::MatrixXd p(n, 3);
    p.leftCols(2) = randomMatrix(n, 2, rng, 300.0, 20.0);
    p.col(2) = p.col(0); // left and right foot of a symmetric population
    const Eigen::MatrixXd z = p.leftCols(2) * randomMatrix(2, k, rng, 0.0, 0.05);
    const FeatureAnalysis fa = fitFeatureAnalysis(p, z);
    QVERIFY(fa.coefficients.allFinite());
    // The duplicate pair shares its coefficient (minimum norm), and the fit is exact.
    QVERIFY((fa.coefficients.col(0) - fa.coefficients.col(2)).norm() < 1e-6);
    for (Eigen::Index i = 0; i < n; i += 7)
      QVERIFY((normalisedWeights(fa, p.row(i).transpose()) - z.row(i).transpose()).norm() < 1e-4);
  }

  void leftAndRightThatDifferByMeshNoiseAreOneMeasurement() {
    // A symmetric population measured on a mesh that is not quite: right = left + 0.01 mm of
    // noise. The weights follow left - right in the training bodies (the high components fit
    // the noise); a person with equal sides, 0.05 mm off the training mean's difference, must
    // not get those components tens of standard deviations out.
    std::mt19937 rng(29);
    const Eigen::Index n = 200, k = 4;
    Eigen::MatrixXd p(n, 3);
    p.leftCols(2) = randomMatrix(n, 2, rng, 300.0, 20.0);
    p.col(2) = p.col(0) + randomMatrix(n, 1, rng, 0.05, 0.01);
    Eigen::MatrixXd z = p.leftCols(2).rowwise() - p.leftCols(2).colwise().mean();
    z = (z * randomMatrix(2, k, rng, 0.0, 0.05)).eval();
    z.col(k - 1) = (p.col(2) - p.col(0)).array() - 0.05; // noise that a component follows
    z.col(k - 1) /= std::sqrt(z.col(k - 1).squaredNorm() / double(n - 1));
    const FeatureAnalysis fa = fitFeatureAnalysis(p, z);
    const Eigen::VectorXd person = normalisedWeights(fa, Eigen::Vector3d(310.0, 300.0, 310.0));
    QVERIFY2(person.cwiseAbs().maxCoeff() < 3.0, qPrintable(QString::number(person.cwiseAbs().maxCoeff())));
    // What the measurements do say is still learnt: the weights of the first components.
    for (Eigen::Index i = 0; i < n; i += 17) {
      const double error =
          (normalisedWeights(fa, p.row(i).transpose()).head(k - 1) - z.row(i).head(k - 1).transpose()).norm();
      QVERIFY2(error < 1e-2, qPrintable(QString::number(error))); // weights of about 1
    }
  }

  void fewerSubjectsThanMeasurementsNeedARidge() {
    std::mt19937 rng(14);
    const Eigen::MatrixXd p = randomMatrix(6, 20, rng, 400.0, 30.0);
    const Eigen::MatrixXd z = randomMatrix(6, 5, rng);
    const FeatureAnalysis fa = fitFeatureAnalysis(p, z);
    QVERIFY(fa.ridge > 0.0);
    QVERIFY(fa.coefficients.allFinite());
    QCOMPARE(fa.coefficients.rows(), Eigen::Index(5));
    QCOMPARE(fa.coefficients.cols(), Eigen::Index(21));
  }

  void constantMeasurementIsHarmless() {
    std::mt19937 rng(15);
    Eigen::MatrixXd p = randomMatrix(30, 2, rng, 100.0, 10.0);
    p.col(1).setConstant(250.0);
    const Eigen::MatrixXd z = p.col(0) * 0.1;
    const FeatureAnalysis fa = fitFeatureAnalysis(p, z);
    QVERIFY(fa.coefficients.allFinite());
    QVERIFY(std::abs(fa.coefficients(0, 1)) < 1e-12);
  }

  void refusesBadInput() {
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             fitFeatureAnalysis(Eigen::MatrixXd(1, 2), Eigen::MatrixXd(1, 2)));
    Eigen::MatrixXd p = Eigen::MatrixXd::Ones(4, 2), z = Eigen::MatrixXd::Ones(3, 2);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, fitFeatureAnalysis(p, z));
    z = Eigen::MatrixXd::Ones(4, 2);
    p(1, 1) = std::nan("");
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, fitFeatureAnalysis(p, z));
  }

  void clampsEachWeight() {
    const Eigen::Vector4d z(-5.0, -1.0, 2.9, 3.5);
    const Eigen::VectorXd c = clampWeights(z, 3.0);
    QCOMPARE(c(0), -3.0);
    QCOMPARE(c(1), -1.0);
    QCOMPARE(c(2), 2.9);
    QCOMPARE(c(3), 3.0);
  }
};

QTEST_APPLESS_MAIN(FeatureAnalysisTest)
#include "FeatureAnalysisTest.moc"
