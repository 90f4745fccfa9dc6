#include "core/model/ScaledBasis.h"

#include "core/model/ShapeSpace.h"
#include "ToyPopulation.h"

#include <QtTest>

using namespace mensura;

class ScaledBasisTest : public QObject {
  Q_OBJECT
private slots:
  // The float basis reconstructs and projects as the double one does, to float rounding of
  // the displacement from the mean.
  void agreesWithTheShapeSpace() {
    const TrainingSet set = test::toyTrainingSet(12, 1500, 4);
    std::vector<const Vertices*> shapes;
    for (const auto& s : set.subjects)
      shapes.push_back(&s.vertices);
    const ShapeSpace space = principalComponents(shapes).space;
    const ScaledBasis b = scaledBasis(space);
    QCOMPARE(b.rows(), space.basis.rows());
    QCOMPARE(b.cols(), space.basis.cols());
    Eigen::VectorXd z(space.sd.size());
    for (Eigen::Index i = 0; i < z.size(); ++i)
      z(i) = std::sin(1.0 + double(i)) * 2.0;
    const Vertices exact = shapeFromWeights(space, z.cwiseProduct(space.sd));
    const Vertices fast = shapeFromNormalised(space, b, z);
    Vertices mean(exact.rows(), 3);
    asShapeVector(mean) = space.mean;
    const double displacement = (exact - mean).cwiseAbs().maxCoeff();
    QVERIFY(displacement > 1.0);
    QVERIFY2((exact - fast).cwiseAbs().maxCoeff() < 1e-6 * displacement,
             qPrintable(QString::number((exact - fast).cwiseAbs().maxCoeff())));
    const Eigen::VectorXd back = normalisedOfShape(space, b, exact);
    QVERIFY2((back - z).cwiseAbs().maxCoeff() < 1e-5 * z.cwiseAbs().maxCoeff(),
             qPrintable(QString::number((back - z).cwiseAbs().maxCoeff())));
    QVERIFY((back - weightsOfShape(space, exact).cwiseQuotient(space.sd)).norm() < 1e-4);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             shapeFromNormalised(space, b, Eigen::VectorXd::Zero(1 + z.size())));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             normalisedOfShape(space, b, Vertices::Zero(3, 3)));
  }
};

QTEST_APPLESS_MAIN(ScaledBasisTest)
#include "ScaledBasisTest.moc"
