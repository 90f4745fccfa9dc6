// The evaluation's contenders on a toy population with a held-out subject as the truth: one
// outcome per asked method in order, each the stage of one predictor run it stands for (its
// body, its measurements, its time), errors |achieved - target| only where a target is given,
// the vertex distances to the true surface only with a truth, and bad arguments refused.
#include "core/eval/MethodSuite.h"

#include "../model/ToyPopulation.h"
#include "core/model/Training.h"

#include <QtTest>

#include <cmath>

using namespace mensura;
using namespace mensura::eval;
using Contender = mensura::eval::Method; // (mensura::Method is the predictor's)

class MethodSuiteTest : public QObject {
  Q_OBJECT
  std::shared_ptr<const Model> model_;
  Vertices truth_;
  Eigen::VectorXd truthValues_;

private slots:
  void initTestCase() {
    TrainingSet set = test::toyTrainingSet(31, 1500, 5);
    truth_ = set.subjects.back().vertices; // held out
    set.subjects.pop_back();
    model_ = std::make_shared<const Model>(trainModel(set));
    truthValues_ = Measurer(model_->faces, model_->measurementSet).measureAll(truth_);
  }

  void eachMethodIsItsStageOfOneRun() {
    const MethodSuite suite(model_, {Contender::Full, Contender::FeatureAnalysis, Contender::Pca},
                            nullptr);
    Targets targets(std::size_t(model_->measurementCount()));
    for (int i = 0; i < model_->measurementCount(); ++i) targets[std::size_t(i)] = truthValues_[i];
    const SurfaceDistance surface(truth_, model_->faces);
    const std::vector<MethodOutcome> out = suite.run(targets, {}, &truth_, &surface, true);
    QCOMPARE(int(out.size()), 3);
    QCOMPARE(out[0].method, Contender::Full); // in the order asked
    QCOMPARE(out[1].method, Contender::FeatureAnalysis);
    QCOMPARE(out[2].method, Contender::Pca);
    const Measurer& measurer = suite.measurer();
    for (const MethodOutcome& o : out) {
      QCOMPARE(int(o.vertices.rows()), model_->vertexCount());
      // What the body measures, and the errors against the truth's own values.
      const Eigen::VectorXd measured = measurer.measureAll(o.vertices);
      QVERIFY((measured - o.achieved).cwiseAbs().maxCoeff() < 1e-6);
      QVERIFY(o.vertexError.has_value());
      QVERIFY(o.seconds > 0.0);
    }
    // The stages refine: fa, then pca, then full come closer to the truth.
    const auto mean = [](const MethodOutcome& o) {
      double sum = 0;
      for (const double e : o.absoluteErrors) sum += e;
      return sum / double(o.absoluteErrors.size());
    };
    QVERIFY2(mean(out[0]) <= mean(out[2]) && mean(out[2]) <= mean(out[1]),
             qPrintable(QString("fa %1, pca %2, full %3")
                            .arg(mean(out[1])).arg(mean(out[2])).arg(mean(out[0]))));
    // Full meets the held-out body's own values to micrometres; a composite's error is its
    // parts' Table-3 error against the truth instead, which the path it takes decides.
    for (int i = 0; i < model_->measurementCount(); ++i) {
      const MeasurementDefinition& d = model_->measurementSet.measurements[std::size_t(i)];
      const double e = out[0].absoluteErrors[std::size_t(i)];
      if (d.kind() == MeasurementKind::Composite)
        QVERIFY(e > 0.0);
      else
        QVERIFY2(e < 0.01, qPrintable(QString("%1: %2").arg(d.name.c_str()).arg(e)));
    }
    QVERIFY(out[0].vertexError->rms < out[1].vertexError->rms);
    // Timed by the stages they include.
    QVERIFY(out[1].seconds <= out[2].seconds && out[2].seconds <= out[0].seconds);
  }

  void errorsOnlyWhereGivenAndNoTruthNoDistances() {
    const MethodSuite suite(model_, {Contender::FeatureAnalysis}, nullptr);
    Targets targets(std::size_t(model_->measurementCount()));
    const int stature = model_->measurementSet.indexOf("stature");
    targets[std::size_t(stature)] = truthValues_[stature];
    const MethodOutcome o = suite.run(targets, {}).front();
    for (int i = 0; i < model_->measurementCount(); ++i)
      QCOMPARE(std::isnan(o.absoluteErrors[std::size_t(i)]), i != stature);
    QCOMPARE(o.absoluteErrors[std::size_t(stature)],
             std::abs(o.achieved[stature] - truthValues_[stature]));
    QVERIFY(!o.vertexError);
    QCOMPARE(o.vertices.rows(), Eigen::Index(0)); // not asked to keep them
  }

  void badArgumentsAreRefused() {
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MethodSuite(model_, {}, nullptr));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             MethodSuite(model_, {Contender::Sgplvm}, nullptr));
    const MethodSuite suite(model_, {Contender::FeatureAnalysis}, nullptr);
    const Targets none(std::size_t(model_->measurementCount()));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, suite.run(none, {}, &truth_, nullptr));
  }
};

QTEST_APPLESS_MAIN(MethodSuiteTest)
#include "MethodSuiteTest.moc"
