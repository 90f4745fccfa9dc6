// The designer's state without widgets: undo and redo of every kind of edit, drags merging into
// one step, designs applied by name, and predictions that meet the targets.
#include "ui/DesignSession.h"

#include "core/model/TargetRange.h"

#include "LoadedTestModel.h"

#include <QSignalSpy>
#include <QtTest>

using namespace mensura;
using namespace mensura::ui;

namespace {
const LoadedModel& loaded() {
  return test::loadedTestModel();
}

// The test population with a left/right pair: the side line on either side of the body.
const LoadedModel& sided() {
  static const LoadedModel m = [] {
    TrainingSet set = test::testPopulation();
    for (const auto& [name, j] : {std::pair{"side_length_left", 0}, std::pair{"side_length_right", 12}}) {
      MeasurementDefinition d;
      d.name = name;
      d.label = name;
      d.shape = GeodesicDefinition{test::ringVertex(2, j), test::ringVertex(15, j)};
      set.measurementSet.measurements.push_back(d);
    }
    return prepareModel(std::make_shared<const Model>(trainModel(set)), "sided");
  }();
  return m;
}
} // namespace

class DesignSessionTest : public QObject {
  Q_OBJECT
  std::unique_ptr<DesignSession> session_;
  int waist_ = -1, stature_ = -1;

  void waitForFinal() { QTRY_VERIFY_WITH_TIMEOUT(session_->isFinal(), 20000); }

private slots:
  void init() {
    session_ = std::make_unique<DesignSession>();
    session_->setModel(loaded());
    waist_ = session_->model().measurementSet.indexOf("waist_circumference");
    stature_ = session_->model().measurementSet.indexOf("stature");
    waitForFinal();
  }
  void cleanup() { session_.reset(); }

  // The symmetry link: one side sets both in one step; off, the sides part; a design keeps them.
  void leftAndRightMoveTogetherWhileLinked() {
    session_->setModel(sided());
    const MeasurementSet& set = session_->model().measurementSet;
    const int left = set.indexOf("side_length_left"), right = set.indexOf("side_length_right");
    QCOMPARE(session_->otherSide(left), right);
    QCOMPARE(session_->otherSide(right), left);
    QCOMPARE(session_->otherSide(stature_), -1);
    QVERIFY(session_->symmetric()); // on by default
    session_->setTarget(left, 1300.0);
    QCOMPARE(session_->targets()[std::size_t(right)], std::optional<double>(1300.0));
    QCOMPARE(session_->undoStack()->count(), 1);
    QVERIFY(session_->undoStack()->undoText().contains("both sides"));
    // A drag on one side merges into one step for both.
    session_->setTarget(right, 1310.0, 7);
    session_->setTarget(right, 1320.0, 7);
    QCOMPARE(session_->undoStack()->count(), 2);
    QCOMPARE(session_->targets()[std::size_t(left)], std::optional<double>(1320.0));
    session_->undoStack()->undo();
    QCOMPARE(session_->targets()[std::size_t(left)], std::optional<double>(1300.0));
    QCOMPARE(session_->targets()[std::size_t(right)], std::optional<double>(1300.0));
    session_->setSymmetric(false);
    session_->setTarget(left, 1250.0);
    QCOMPARE(session_->targets()[std::size_t(right)], std::optional<double>(1300.0)); // apart
    // An asymmetric design opens as saved, link or not.
    session_->setSymmetric(true);
    const Design d = session_->design();
    session_->resetAll();
    session_->applyDesign(d);
    QCOMPARE(session_->targets()[std::size_t(left)], std::optional<double>(1250.0));
    QCOMPARE(session_->targets()[std::size_t(right)], std::optional<double>(1300.0));
    waitForFinal();
  }

  void percentilesFollowThePopulationsSex() {
    QVERIFY(!session_->percentile(session_->model().measurementSet.indexOf("chest_breadth"), 300).has_value());
    session_->setPopulationSex(AnsurGroup::Female);
    const double women = *session_->percentile(stature_, 1700.0);
    session_->setPopulationSex(AnsurGroup::Male);
    const double men = *session_->percentile(stature_, 1700.0);
    QVERIFY2(women > 80 && men < 30, qPrintable(QString("%1 %2").arg(women).arg(men)));
  }

  // The body readout: the mean body is P0, a training subject ranks among the others, and a
  // body far out is beyond them all.
  void typicalityIsAPercentileOfTheTrainingSet() {
    const Model& m = session_->model();
    QCOMPARE(session_->typicalityPercentile(m.measurementStatistics.mean), 0.0);
    std::vector<double> ranks;
    for (Eigen::Index s = 0; s < m.trainingMeasurements.rows(); ++s)
      ranks.push_back(session_->typicalityPercentile(m.trainingMeasurements.row(s).transpose()));
    std::sort(ranks.begin(), ranks.end());
    // Each subject is closer than itself to none: ranks 0, 1/n, 2/n, ... (up to ties).
    QCOMPARE(ranks.front(), 0.0);
    QVERIFY(std::abs(ranks.back() - 100.0 * (double(ranks.size()) - 1) / double(ranks.size())) < 1e-9);
    Eigen::VectorXd far = m.measurementStatistics.mean;
    far[waist_] += 10 * std::sqrt(m.measurementStatistics.covariance(waist_, waist_));
    QCOMPARE(session_->typicalityPercentile(far), 100.0);
  }

  void rangesAreFourSdAroundTheMean() {
    const MeasurementRange& r = session_->range(waist_);
    const double sd = std::sqrt(session_->model().measurementStatistics.covariance(waist_, waist_));
    QVERIFY(std::abs(r.high - r.low - 8 * sd) < 1e-6);
    QVERIFY(r.contains(r.mean) && !r.contains(r.mean + 5 * sd));
  }

  // A 50 m stature or a 1 mm waist is a typo or another unit: refused, as the CLI refuses it,
  // with the reason; the range is core/model/TargetRange's.
  void absurdTargetsAreRefused() {
    const TargetRange range =
        acceptedTargetRange(session_->model().measurementStatistics, stature_);
    for (const double absurd : {50000.0, 1.0, range.high * 1.01, range.low * 0.99}) {
      QVERIFY2(session_->targetProblem(stature_, absurd).contains("absurd"),
               qPrintable(session_->targetProblem(stature_, absurd)));
      session_->setTarget(stature_, absurd);
      QVERIFY(!session_->targets()[std::size_t(stature_)]);
    }
    QCOMPARE(session_->undoStack()->count(), 0);
    const double fine = session_->range(stature_).high; // the slider's end: accepted
    QVERIFY(session_->targetProblem(stature_, fine).isEmpty());
    session_->setTarget(stature_, fine);
    QCOMPARE(session_->targets()[std::size_t(stature_)], std::optional<double>(fine));
  }

  void undoAndRedoRestoreTargets() {
    QUndoStack& undo = *session_->undoStack();
    session_->setTarget(waist_, 800.0);
    session_->setTarget(stature_, 1800.0);
    session_->setTarget(waist_, 820.0);
    QCOMPARE(undo.count(), 3);
    undo.undo();
    QCOMPARE(session_->targets()[std::size_t(waist_)], std::optional<double>(800.0));
    undo.undo();
    QVERIFY(!session_->targets()[std::size_t(stature_)].has_value());
    undo.redo();
    QCOMPARE(session_->targets()[std::size_t(stature_)], std::optional<double>(1800.0));
    session_->setTarget(waist_, std::nullopt); // unpin is an edit too
    QVERIFY(!session_->targets()[std::size_t(waist_)].has_value());
    undo.undo();
    QCOMPARE(session_->targets()[std::size_t(waist_)], std::optional<double>(800.0));
  }

  void aDragIsOneUndoStep() {
    QUndoStack& undo = *session_->undoStack();
    for (int i = 0; i < 20; ++i) session_->setTarget(waist_, 780.0 + i, 42);
    QCOMPARE(undo.count(), 1);
    QCOMPARE(session_->targets()[std::size_t(waist_)], std::optional<double>(799.0));
    for (int i = 0; i < 5; ++i) session_->setTarget(waist_, 700.0 + i, 43); // the next drag
    QCOMPARE(undo.count(), 2);
    undo.undo();
    QCOMPARE(session_->targets()[std::size_t(waist_)], std::optional<double>(799.0));
    undo.undo();
    QVERIFY(!session_->targets()[std::size_t(waist_)].has_value());
  }

  void resetAllIsUndoable() {
    session_->setTarget(waist_, 800.0);
    session_->setTarget(stature_, 1800.0);
    session_->resetAll();
    for (const auto& t : session_->targets()) QVERIFY(!t);
    session_->undoStack()->undo();
    QCOMPARE(session_->targets()[std::size_t(waist_)], std::optional<double>(800.0));
    QCOMPARE(session_->targets()[std::size_t(stature_)], std::optional<double>(1800.0));
  }

  void parametersAreUndoable() {
    PredictionParameters p = session_->parameters();
    p.l = 1.5;
    p.method = Method::Pca;
    session_->setParameters(p);
    QCOMPARE(session_->parameters().l, 1.5);
    session_->undoStack()->undo();
    QCOMPARE(session_->parameters().l, PredictionParameters{}.l);
    QCOMPARE(session_->parameters().method, Method::Full);
  }

  void designsApplyByName() {
    Design d;
    d.targets = {{"stature", 1790.0}, {"no_such_measurement", 12.0}};
    d.parameters.s = 2;
    d.unit = LengthUnit::Inch;
    const QStringList unknown = session_->applyDesign(d);
    QCOMPARE(unknown, QStringList{"no_such_measurement"});
    QCOMPARE(session_->targets()[std::size_t(stature_)], std::optional<double>(1790.0));
    QCOMPARE(session_->parameters().s, 2);
    QCOMPARE(session_->unit(), LengthUnit::Inch);
    const Design back = session_->design();
    QCOMPARE(back.targets.size(), std::size_t(1));
    QCOMPARE(back.targets.at("stature"), 1790.0);
    session_->undoStack()->undo(); // the whole design is one step
    QVERIFY(!session_->targets()[std::size_t(stature_)].has_value());
    QCOMPARE(session_->parameters().s, PredictionParameters{}.s);
  }

  void predictionMeetsTheTargets() {
    QSignalSpy results(session_.get(), &DesignSession::resultChanged);
    const double waist = session_->range(waist_).mean + 1.5 * session_->range(waist_).sd;
    const double stature = session_->range(stature_).mean - session_->range(stature_).sd;
    session_->setTarget(waist_, waist);
    session_->setTarget(stature_, stature);
    waitForFinal();
    const auto& r = session_->result()->result;
    const Measurer& m = test::testMeasurer();
    QVERIFY(std::abs(m.measure(waist_, r.vertices) - waist) < 1.0);
    QVERIFY(std::abs(m.measure(stature_, r.vertices) - stature) < 1.0);
    QVERIFY(!r.measurements[std::size_t(waist_)].inferred);
    QVERIFY(r.measurements[std::size_t(session_->model().measurementSet.indexOf("hip_circumference"))].inferred);
    QCOMPARE(*session_->shape(), r.vertices); // the scene shows the final body
  }

  void aNewModelKeepsTargetsByName() {
    session_->setTarget(waist_, 810.0);
    session_->undoStack()->setClean();
    session_->setModel(loaded());
    QCOMPARE(session_->targets()[std::size_t(waist_)], std::optional<double>(810.0));
    QCOMPARE(session_->undoStack()->count(), 0); // a new model starts a new history
  }
};

QTEST_GUILESS_MAIN(DesignSessionTest)
#include "DesignSessionTest.moc"
