#include "core/model/Training.h"

#include "ToyPopulation.h"
#include "core/common/InputError.h"
#include "core/io/ModelFile.h"
#include "core/measure/Measurer.h"
#include "core/model/FeatureAnalysis.h"
#include "core/model/ShapeSpace.h"

#include <QtTest>

#include <map>

using namespace mensura;

class TrainingTest : public QObject {
  Q_OBJECT
private slots:
  void buildsAConsistentModel() {
    const TrainingSet set = test::toyTrainingSet(30, 1500);
    std::vector<std::string> steps;
    const Model model = trainModel(set, {}, [&](const std::string& step, int done, int total) {
      QVERIFY(done >= 0 && done <= total);
      if (steps.empty() || steps.back() != step) steps.push_back(step);
    });
    checkModel(model); // every size agrees, everything finite
    QCOMPARE(steps, (std::vector<std::string>{"measuring", "pca", "feature analysis"}));
    QCOMPARE(model.measurementCount(), int(set.measurementSet.measurements.size()));
    QCOMPARE(model.vertexCount(), set.templateMesh.vertexCount());
    QCOMPARE(model.trainingMeasurements.rows(), Eigen::Index(30));
    QVERIFY(model.componentCount() <= 29);

    const Measurer measurer(model.faces, model.measurementSet);
    for (int i : {0, 17, 29})
      QVERIFY((model.trainingMeasurements.row(i).transpose() -
               measurer.measureAll(set.subjects[std::size_t(i)].vertices))
                  .norm() == 0.0);
    QVERIFY((model.measurementStatistics.mean -
             model.trainingMeasurements.colwise().mean().transpose())
                .norm() < 1e-9);
    QVERIFY(model.maxTrainingRoughness() > 0.0);

    // The toy's shapes are (almost) linear in a few modes that the measurements see, so feature
    // analysis predicts a training subject's shape to within a fraction of a millimetre.
    const Eigen::VectorXd z = normalisedWeights(model.featureAnalysis,
                                                model.trainingMeasurements.row(4).transpose());
    const Vertices predicted = shapeFromWeights(model.shapeSpace, z.cwiseProduct(model.shapeSpace.sd));
    QVERIFY((predicted - set.subjects[4].vertices).rowwise().norm().maxCoeff() < 2.0);
  }

  void reportsTheEndOfEachStepOnce() {
    const TrainingSet set = test::toyTrainingSet(16, 1000);
    for (const int threads : {1, 2, 4}) {
      std::map<std::string, int> ends;
      int lastDone = -1;
      trainModel(set, {1.0, threads}, [&](const std::string& step, int done, int total) {
        if (step == "measuring") {
          QVERIFY2(done > lastDone, qPrintable(QString("%1 after %2").arg(done).arg(lastDone)));
          lastDone = done;
        }
        if (done == total) ++ends[step];
      });
      QCOMPARE(ends, (std::map<std::string, int>{{"feature analysis", 1}, {"measuring", 1}, {"pca", 1}}));
    }
  }

  void varianceShareReducesTheComponents() {
    const TrainingSet set = test::toyTrainingSet(20, 1000);
    const Model all = trainModel(set);
    const Model some = trainModel(set, {0.9, 0});
    QVERIFY(some.componentCount() < all.componentCount());
    QCOMPARE(some.featureAnalysis.coefficients.rows(), Eigen::Index(some.componentCount()));
  }

  void isDeterministicWhateverTheThreads() {
    const TrainingSet set = test::toyTrainingSet(12, 1000);
    const Model a = trainModel(set, {1.0, 1});
    const Model b = trainModel(set, {1.0, 2});
    QVERIFY(encodeModel(a) == encodeModel(b));
  }

  void refusesSetsThatCannotMakeAModel() {
    TrainingSet set = test::toyTrainingSet(3, 1000);
    TrainingSet one = set;
    one.subjects.resize(1);
    QVERIFY_THROWS_EXCEPTION(InputError, trainModel(one));
    TrainingSet wrong = set;
    wrong.subjects[1].vertices.conservativeResize(10, 3);
    try {
      trainModel(wrong);
      QFAIL("expected InputError");
    } catch (const InputError& e) {
      QVERIFY(std::string(e.what()).find("s1") != std::string::npos);
    }
    TrainingSet nan = set;
    nan.subjects[2].vertices(5, 1) = std::nan("");
    QVERIFY_THROWS_EXCEPTION(InputError, trainModel(nan));
    TrainingSet none = set;
    none.measurementSet.measurements.clear();
    QVERIFY_THROWS_EXCEPTION(InputError, trainModel(none));
    TrainingSet flat = set; // a height from a vertex to itself measures 0
    flat.measurementSet.measurements.push_back(
        test::toyDefinition("zero", HeightDefinition{5, 5}));
    QVERIFY_THROWS_EXCEPTION(InputError, trainModel(flat));
  }

  void cancels() {
    const TrainingSet set = test::toyTrainingSet(5, 1000);
    CancellationSource source;
    source.cancel();
    QVERIFY_THROWS_EXCEPTION(Cancelled, trainModel(set, {}, {}, source.token()));
  }
};

QTEST_APPLESS_MAIN(TrainingTest)
#include "TrainingTest.moc"
