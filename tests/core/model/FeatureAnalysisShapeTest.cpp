#include "core/model/FeatureAnalysisShape.h"

#include "ToyPopulation.h"
#include "core/model/FeatureAnalysis.h"
#include "core/model/Training.h"

#include <QtTest>

#include <algorithm>
#include <functional>
#include <random>

using namespace mensura;

namespace {
// The toy population with 0.05 mm of per-vertex noise, so that, as with real scans, the PCA
// keeps n - 1 = 29 components, more than the 16 from which one clamped component is corrected
// for rather than computed by the full product.
const Model& toyModel() {
  static const Model model = [] {
    TrainingSet set = test::toyTrainingSet(30, 1500);
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 0.05);
    for (auto& subject : set.subjects)
      for (double& x : subject.vertices.reshaped())
        x += noise(rng);
    return trainModel(set);
  }();
  return model;
}

// A measurement vector `spread` training standard deviations from the mean, the signs
// alternating, so that it is no training subject's.
Eigen::VectorXd measurementsAt(const Model& model, double spread) {
  const MeasurementStatistics& s = model.measurementStatistics;
  Eigen::VectorXd p = s.mean;
  for (Eigen::Index i = 0; i < p.size(); ++i)
    p(i) += (i % 2 ? -spread : spread) * std::sqrt(s.covariance(i, i));
  return p;
}

// The toy model with its basis and the composition under test.
struct Composed {
  const Model& model = toyModel();
  const ScaledBasis basis = scaledBasis(model.shapeSpace);
  const FeatureAnalysisShape map{model, basis};
  const Eigen::VectorXd meanMeasurements = model.measurementStatistics.mean;
  const Eigen::VectorXd meanWeights = normalisedWeights(model.featureAnalysis, meanMeasurements);
};

double largestDifference(const Vertices& a, const Vertices& b) {
  return (a - b).cwiseAbs().maxCoeff();
}
} // namespace

class FeatureAnalysisShapeTest : public QObject {
  Q_OBJECT
private slots:
  // The composed map gives the shape mean + B clamp(z) of the full product, to float rounding
  // (the shapes are 1700 mm tall): unclamped; one component clamped, which the composition
  // corrects for; and more than k/16 clamped, where it uses the full product.
  void agreesWithTheFullProduct_data() {
    QTest::addColumn<double>("lShare"); // l between the largest |z| (1) and the next (0)
    QTest::addColumn<int>("minClamped");
    QTest::addColumn<int>("maxClamped");
    const int k = toyModel().componentCount();
    QCOMPARE(k, 29);
    QTest::newRow("none clamped") << 1.5 << 0 << 0;
    QTest::newRow("one clamped") << 0.5 << 1 << 1;
    QTest::newRow("half clamped") << -5.0 << 2 << k - 1;
    QTest::newRow("all clamped") << -1e9 << k << k;
  }
  void agreesWithTheFullProduct() {
    QFETCH(double, lShare);
    QFETCH(int, minClamped);
    QFETCH(int, maxClamped);
    const Composed c;
    const Eigen::VectorXd p = measurementsAt(c.model, 2.0);
    const Eigen::VectorXd unclamped = normalisedWeights(c.model.featureAnalysis, p);
    Eigen::VectorXd sorted = unclamped.cwiseAbs();
    std::sort(sorted.begin(), sorted.end(), std::greater<>());
    const double l = std::max(1e-12, sorted(1) + lShare * (sorted(0) - sorted(1)));
    const Eigen::VectorXd z = clampWeights(unclamped, l);
    const int clamped = int((z.array() != unclamped.array()).count());
    QVERIFY2(clamped >= minClamped && clamped <= maxClamped, qPrintable(QString::number(clamped)));
    const Vertices expected = shapeFromNormalised(c.model.shapeSpace, c.basis, z);
    const double difference = largestDifference(c.map.shape(c.basis, p, unclamped, z), expected);
    QVERIFY2(difference < 1e-4, qPrintable(QString::number(difference)));
  }

  // The PCA weights are centred and the fit has an intercept, so the training mean's
  // measurements give the mean shape: the intercept cancels C_P Pbar in the composition.
  void theMeanMeasurementsGiveTheMeanShape() {
    const Composed c;
    const Eigen::VectorXd &p = c.meanMeasurements, &z = c.meanWeights;
    QVERIFY2(z.cwiseAbs().maxCoeff() < 1e-9, qPrintable(QString::number(z.cwiseAbs().maxCoeff())));
    QVERIFY((c.model.featureAnalysis.coefficients.leftCols(p.size()) * p).norm() > 1.0);
    Vertices mean(c.model.vertexCount(), 3);
    asShapeVector(mean) = c.model.shapeSpace.mean;
    const double difference = largestDifference(c.map.shape(c.basis, p, z, z), mean);
    QVERIFY2(difference < 1e-6, qPrintable(QString::number(difference)));
  }

  void rejectsWhatDoesNotFit() {
    const Composed c;
    const Eigen::VectorXd &p = c.meanMeasurements, &z = c.meanWeights;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             c.map.shape(c.basis, p.head(p.size() - 1), z, z));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, c.map.shape(c.basis, p, z.head(1), z));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, c.map.shape(c.basis.topRows(3), p, z, z));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             FeatureAnalysisShape(c.model, c.basis.leftCols(1)));
    Model other = c.model;
    other.measurementStatistics.mean.conservativeResize(1);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, FeatureAnalysisShape(other, c.basis));
  }
};

QTEST_APPLESS_MAIN(FeatureAnalysisShapeTest)
#include "FeatureAnalysisShapeTest.moc"
