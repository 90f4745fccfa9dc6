// The designer's state without widgets: undo and redo of every kind of edit, drags merging into
// one step, designs applied by name, and predictions that meet the targets.
#include "ui/DesignSession.h"

#include "TestPopulation.h"

#include <QSignalSpy>
#include <QtTest>

using namespace mensura;
using namespace mensura::ui;

namespace {
const LoadedModel& loaded() {
  static const LoadedModel m = prepareModel(test::testModel(), "test population");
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

  void rangesAreFourSdAroundTheMean() {
    const MeasurementRange& r = session_->range(waist_);
    const double sd = std::sqrt(session_->model().measurementStatistics.covariance(waist_, waist_));
    QVERIFY(std::abs(r.high - r.low - 8 * sd) < 1e-6);
    QVERIFY(r.contains(r.mean) && !r.contains(r.mean + 5 * sd));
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
    d.unit = render::LengthUnit::Inch;
    const QStringList unknown = session_->applyDesign(d);
    QCOMPARE(unknown, QStringList{"no_such_measurement"});
    QCOMPARE(session_->targets()[std::size_t(stature_)], std::optional<double>(1790.0));
    QCOMPARE(session_->parameters().s, 2);
    QCOMPARE(session_->unit(), render::LengthUnit::Inch);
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
    const Measurer& m = *loaded().measurer;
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
