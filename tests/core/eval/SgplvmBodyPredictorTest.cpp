// The SGPLVM baseline on a toy population: the training weights are each subject's projection
// onto the shape space; given a training subject's measurements the prediction comes within a
// quarter of the mean body's distance to that subject; components past the variance share are
// predicted as the mean's; mismatched inputs are refused.
#include "core/eval/SgplvmBodyPredictor.h"

#include "../model/ToyPopulation.h"
#include "core/measure/Measurer.h"
#include "core/model/ShapeSpace.h"
#include "core/model/Training.h"

#include <QtTest>

#include <cmath>

using namespace mensura;
using namespace mensura::eval;

namespace {
double rms(const Vertices& a, const Vertices& b) {
  return std::sqrt((a - b).rowwise().squaredNorm().mean());
}
} // namespace

class SgplvmBodyPredictorTest : public QObject {
  Q_OBJECT
  TrainingSet set_;
  std::shared_ptr<const Model> model_;
  Eigen::MatrixXd weights_;

private slots:
  void initTestCase() {
    set_ = test::toyTrainingSet(30, 1500, 9);
    model_ = std::make_shared<const Model>(trainModel(set_));
    std::vector<const Vertices*> subjects;
    for (const TrainingSubject& s : set_.subjects) subjects.push_back(&s.vertices);
    weights_ = trainingWeights(*model_, subjects);
  }

  void trainingWeightsAreTheSubjectsProjections() {
    QCOMPARE(weights_.rows(), Eigen::Index(30));
    QCOMPARE(weights_.cols(), Eigen::Index(model_->componentCount()));
    for (int s : {0, 17, 29}) {
      const Vertices& subject = set_.subjects[std::size_t(s)].vertices;
      const Eigen::VectorXd w = weightsOfShape(model_->shapeSpace, subject);
      QVERIFY((weights_.row(s).transpose() - w).cwiseAbs().maxCoeff() < 1e-9);
      // The shape space holds its own training subjects.
      QVERIFY(rms(shapeFromWeights(model_->shapeSpace, w), subject) < 1e-3);
    }
  }

  void aTrainingSubjectsMeasurementsGiveThatSubject() {
    SharedGplvmOptions options;
    options.trainingIterations = 200;
    const SgplvmBodyPredictor predictor(model_, weights_, options, 0.99);
    QVERIFY(predictor.keptComponents() >= 1 &&
            predictor.keptComponents() <= model_->componentCount());
    const Measurer measurer(model_->faces, model_->measurementSet);
    Vertices mean(model_->vertexCount(), 3);
    asShapeVector(mean) = model_->shapeSpace.mean;
    for (int s : {3, 21}) {
      const Vertices& subject = set_.subjects[std::size_t(s)].vertices;
      const Eigen::VectorXd values = measurer.measureAll(subject);
      Targets targets(std::size_t(model_->measurementCount()));
      for (int i = 0; i < model_->measurementCount(); ++i) targets[std::size_t(i)] = values[i];
      const Eigen::VectorXd w = predictor.weights(targets);
      // Past the kept components, the mean's.
      QVERIFY(w.tail(model_->componentCount() - predictor.keptComponents()).isZero());
      const Vertices body = predictor.predict(targets);
      QVERIFY(rms(body, shapeFromWeights(model_->shapeSpace, w)) < 1e-9);
      // (2-5 mm against the mean's 40-55 mm here: the GP's mean is not the data exactly.)
      QVERIFY2(rms(body, subject) < 0.25 * rms(mean, subject),
               qPrintable(QString("%1 against the mean's %2").arg(rms(body, subject))
                              .arg(rms(mean, subject))));
    }
  }

  void mismatchedInputsAreRefused() {
    SharedGplvmOptions options;
    options.trainingIterations = 20;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             SgplvmBodyPredictor(model_, weights_.topRows(10), options));
    const SgplvmBodyPredictor predictor(model_, weights_, options);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, predictor.weights(Targets(2)));
  }
};

QTEST_APPLESS_MAIN(SgplvmBodyPredictorTest)
#include "SgplvmBodyPredictorTest.moc"
