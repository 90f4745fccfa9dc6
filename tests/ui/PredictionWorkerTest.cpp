// The background worker: results match the targets, rapid requests coalesce, cancellation and
// failures are reported without taking the worker down.
#include "ui/PredictionWorker.h"

#include "core/measure/Measurer.h"

#include "TestPopulation.h"

#include <QSignalSpy>
#include <QtTest>

using namespace mensura;
using namespace mensura::ui;

namespace {
struct Fixture {
  std::shared_ptr<const Model> model = test::testModel();
  std::shared_ptr<const Predictor> predictor = std::make_shared<const Predictor>(model);
  std::shared_ptr<const Measurer> measurer =
      std::make_shared<const Measurer>(model->faces, model->measurementSet);
};
Fixture& fixture() {
  static Fixture f;
  return f;
}
int waist() {
  return fixture().model->measurementSet.indexOf("waist_circumference");
}

Targets waistTarget(double mm) {
  Targets t(std::size_t(fixture().model->measurementCount()));
  t[std::size_t(waist())] = mm;
  return t;
}
} // namespace

// QSignalSpy records in the emitting (worker) thread, possibly before a spy.wait() would start:
// the tests wait on the counts instead.
class PredictionWorkerTest : public QObject {
  Q_OBJECT
private slots:
  void resultMeetsTheTarget() {
    PredictionWorker worker;
    worker.setModel(fixture().predictor);
    QSignalSpy shapes(&worker, &PredictionWorker::shapeReady);
    QSignalSpy finished(&worker, &PredictionWorker::finished);
    QSignalSpy failed(&worker, &PredictionWorker::failed);
    const double mean = fixture().model->measurementStatistics.mean(waist());
    const quint64 id = worker.request(waistTarget(mean * 1.08), {});
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() + failed.count() > 0, 20000);
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.at(0).at(1).toString()));
    const auto output = finished.at(0).at(0).value<std::shared_ptr<const PredictionOutput>>();
    QCOMPARE(output->id, id);
    const double measured = fixture().measurer->measure(waist(), output->result.vertices);
    QVERIFY2(std::abs(measured - mean * 1.08) < 1.0,
             qPrintable(QString("measured %1, target %2").arg(measured).arg(mean * 1.08)));
    // The result carries the final shape's linearisations, which the overlays draw.
    QCOMPARE(int(output->result.linearisations.size()), fixture().model->measurementCount());
    QCOMPARE(output->result.linearisations[std::size_t(waist())].value, measured);
    // Feature analysis's shape was reported once (request() posted it: the loop may not have
    // run yet), and the refinement's after it.
    QCoreApplication::processEvents();
    QVERIFY(shapes.count() >= 2);
    int featureAnalysisShapes = 0;
    for (const QList<QVariant>& shape : shapes)
      featureAnalysisShapes += shape.at(1).value<Stage>() == Stage::FeatureAnalysis;
    QCOMPARE(featureAnalysisShapes, 1);
  }

  void featureAnalysisReachesTheReceiverFirst() {
    PredictionWorker worker;
    worker.setModel(fixture().predictor);
    // As the designer receives them: queued, in the receiver's thread.
    QObject receiver;
    struct Received {
      Stage stage;
      std::shared_ptr<const Vertices> shape;
      bool finished;
    };
    std::vector<Received> received;
    connect(&worker, &PredictionWorker::shapeReady, &receiver,
            [&](quint64, Stage stage, bool finished, std::shared_ptr<const Vertices> v) {
              received.push_back({stage, std::move(v), finished});
            });
    QSignalSpy finished(&worker, &PredictionWorker::finished);
    const Targets targets = waistTarget(fixture().model->measurementStatistics.mean(waist()) * 1.1);
    worker.request(targets, {});
    // Computed in request(): it arrives with the first events processed, whatever the thread does.
    QCoreApplication::processEvents();
    QVERIFY(!received.empty());
    QCOMPARE(received.front().stage, Stage::FeatureAnalysis);
    QVERIFY(*received.front().shape == fixture().predictor->featureAnalysis(targets));
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() > 0, 20000);
    QCoreApplication::processEvents();
    const auto output = finished.at(0).at(0).value<std::shared_ptr<const PredictionOutput>>();
    QVERIFY(*received.front().shape == output->result.featureAnalysisVertices);
    QVERIFY(std::count_if(received.begin(), received.end(), [](const auto& r) {
              return r.stage == Stage::FeatureAnalysis;
            }) == 1);
    // Stage 1's last shape, not stage 2's: the result carries that one.
    QVERIFY(std::any_of(received.begin(), received.end(), [&](const auto& r) {
      return r.stage == Stage::Stage1 && *r.shape == output->result.stage1Vertices;
    }));
    QVERIFY(std::none_of(received.begin(), received.end(),
                         [](const auto& r) { return r.stage == Stage::Stage2 && r.finished; }));
  }

  void rapidRequestsCoalesce() {
    PredictionWorker worker;
    worker.setModel(fixture().predictor);
    QSignalSpy finished(&worker, &PredictionWorker::finished);
    const double mean = fixture().model->measurementStatistics.mean(waist());
    quint64 last = 0;
    double lastTarget = 0;
    for (int i = 0; i < 50; ++i) {
      lastTarget = mean * (0.95 + 0.002 * i);
      last = worker.request(waistTarget(lastTarget), {});
    }
    QTRY_VERIFY_WITH_TIMEOUT(worker.idle(), 20000);
    QCoreApplication::processEvents();
    const PredictionWorker::Counters c = worker.counters();
    QCOMPARE(c.requested, 50);
    QVERIFY2(c.completed <= 3, qPrintable(QString("%1 predictions completed").arg(c.completed)));
    // Each request computes feature analysis first, so the thread may start several jobs
    // meanwhile: every one it started was cancelled or completed.
    QCOMPARE(c.started, c.completed + c.cancelled);
    QVERIFY(finished.count() >= 1);
    const auto output = finished.last().at(0).value<std::shared_ptr<const PredictionOutput>>();
    QCOMPARE(output->id, last);
    QVERIFY(std::abs(fixture().measurer->measure(waist(), output->result.vertices) - lastTarget) <
            1.0);
  }

  void cancellationStopsTheJob() {
    PredictionWorker worker;
    worker.setModel(fixture().predictor);
    QSignalSpy cancelled(&worker, &PredictionWorker::cancelled);
    QSignalSpy finished(&worker, &PredictionWorker::finished);
    QSignalSpy failed(&worker, &PredictionWorker::failed);
    // Cancel at the thread's first shape (stage 1's), from the worker thread itself, so the job
    // is certainly still running (stage 2 is to come). Feature analysis's comes from request().
    connect(
        &worker, &PredictionWorker::shapeReady, &worker,
        [&worker](quint64, Stage stage) {
          if (stage != Stage::FeatureAnalysis) worker.cancelAll();
        },
        Qt::DirectConnection);
    const double mean = fixture().model->measurementStatistics.mean(waist());
    const quint64 id = worker.request(waistTarget(mean * 1.1), {});
    QTRY_VERIFY_WITH_TIMEOUT(cancelled.count() + failed.count() + finished.count() > 0, 10000);
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.at(0).at(1).toString()));
    QCOMPARE(cancelled.count(), 1);
    QCOMPARE(cancelled.at(0).at(0).toULongLong(), id);
    QTRY_VERIFY(worker.idle());
    QCOMPARE(finished.count(), 0);
    QCOMPARE(worker.counters().cancelled, 1);
    // A cancelled worker takes the next request as usual.
    worker.disconnect(&worker);
    worker.request(waistTarget(mean), {});
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() > 0, 20000);
  }

  void failureIsReportedAndTheWorkerGoesOn() {
    PredictionWorker worker;
    worker.setModel(fixture().predictor);
    QSignalSpy failed(&worker, &PredictionWorker::failed);
    QSignalSpy finished(&worker, &PredictionWorker::finished);
    worker.request(waistTarget(-5.0), {}); // not a length: the predictor refuses it
    QTRY_VERIFY_WITH_TIMEOUT(failed.count() > 0, 10000);
    QVERIFY(!failed.at(0).at(1).toString().isEmpty());
    worker.request(Targets(1), {}); // wrong size
    QTRY_VERIFY_WITH_TIMEOUT(failed.count() > 1, 10000);
    const double mean = fixture().model->measurementStatistics.mean(waist());
    worker.request(waistTarget(mean), {});
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() > 0, 20000);
    QCOMPARE(worker.counters().failed, 2);
  }

  void noModelIsAFailureNotACrash() {
    PredictionWorker worker;
    QSignalSpy failed(&worker, &PredictionWorker::failed);
    worker.request(Targets(3), {});
    QTRY_VERIFY_WITH_TIMEOUT(failed.count() > 0, 5000);
  }
};

QTEST_GUILESS_MAIN(PredictionWorkerTest)
#include "PredictionWorkerTest.moc"
