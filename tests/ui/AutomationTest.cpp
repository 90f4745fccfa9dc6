// Scripted starts without the main window (under xvfb-run): screenshots once the final body is
// drawn, then finished(0); an error with --quit gives finished(1) and no screenshot; the latency
// probe moves the real sliders and reports what it measured.
#include "ui/Automation.h"

#include "TestPopulation.h"
#include "core/io/TrainingSetFile.h"
#include "ui/DesignFiles.h"
#include "ui/LatencyProbe.h"
#include "ui/MeasurementPanel.h"
#include "ui/SurfaceFormat.h"
#include "ui/Viewport.h"

#include <QHBoxLayout>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>

using namespace mensura;
using namespace mensura::ui;

namespace {
// The parts a window would build, without the window.
struct Parts {
  DesignSession session;
  ModelLoader loader;
  QWidget window;
  Viewport* viewport = new Viewport(&window);
  MeasurementPanel* panel = new MeasurementPanel(session, &window);
  BodyView body{session, *viewport};
  DesignFiles files{session, *viewport, window};
  Parts() {
    auto* layout = new QHBoxLayout(&window);
    layout->addWidget(panel);
    layout->addWidget(viewport, 1);
    window.resize(900, 600);
    window.show();
    // The window's own handler, which Automation expects to have run before it hears.
    QObject::connect(&loader, &ModelLoader::loaded, &session,
                     [this](std::shared_ptr<const LoadedModel> m, bool) { session.setModel(*m); });
  }
  Automation::Parts automationParts() { return {session, loader, body, files, *viewport, *panel}; }
};
} // namespace

class AutomationTest : public QObject {
  Q_OBJECT
public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private:
  QTemporaryDir dir_;
  QString set_;

private slots:
  void initTestCase() {
    set_ = dir_.filePath("set");
    writeTrainingSet(set_.toStdString(), test::testPopulation(12));
  }

  void screenshotsThenQuit() {
    Parts parts;
    Automation automation(parts.automationParts());
    QSignalSpy finished(&automation, &Automation::finished);
    StartupOptions options;
    options.set = set_;
    options.screenshot = dir_.filePath("view.png");
    options.windowScreenshot = dir_.filePath("window.png");
    options.quit = true;
    options.noCache = true;
    options.colourMap = ColourMap::DistanceToMean;
    options.overlays = false;
    QVERIFY(options.isAutomated());
    QCOMPARE(options.modelSource().kind, ModelSource::Kind::TrainingSet);
    automation.start(options);
    QVERIFY(!parts.body.overlaysVisible());
    parts.loader.load(options.modelSource());
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
    QCOMPARE(finished.at(0).at(0).toInt(), 0);
    QVERIFY(parts.session.isFinal());
    QCOMPARE(parts.body.colourMap(), ColourMap::DistanceToMean);
    const QImage view(options.screenshot);
    QCOMPARE(view.size(), parts.viewport->size() * parts.viewport->devicePixelRatio());
    QVERIFY(!QImage(options.windowScreenshot).isNull());
  }

  void anErrorWithQuitExitsWithOneAndSavesNothing() {
    Parts parts;
    Automation automation(parts.automationParts());
    QSignalSpy finished(&automation, &Automation::finished);
    QSignalSpy failed(&parts.files, &DesignFiles::failed);
    StartupOptions options;
    options.set = set_;
    options.design = dir_.filePath("missing.mensura-design.json");
    options.screenshot = dir_.filePath("never.png");
    options.quit = true;
    options.noCache = true;
    automation.start(options);
    parts.loader.load(options.modelSource());
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
    QCOMPARE(finished.at(0).at(0).toInt(), 1);
    QCOMPARE(failed.count(), 1);
    QVERIFY(!QFile::exists(options.screenshot));
  }

  void aFailedModelWithQuitExitsWithOne() {
    Parts parts;
    Automation automation(parts.automationParts());
    QSignalSpy finished(&automation, &Automation::finished);
    StartupOptions options;
    options.set = dir_.filePath("not-a-set");
    options.quit = true;
    automation.start(options);
    parts.loader.load(options.modelSource());
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 30000);
    QCOMPARE(finished.at(0).at(0).toInt(), 1);
  }

  // Four steps: two from rest, two bursts of moves while predicting; every step ends with its
  // final body drawn, so each kind has its counts and non-negative times.
  void theLatencyProbeMeasuresEveryStep() {
    Parts parts;
    parts.session.setModel(prepareModel(test::testModel(), "test population"));
    QTRY_VERIFY_WITH_TIMEOUT(parts.session.isFinal(), 20000);
    LatencyProbe probe(parts.session, parts.body, *parts.viewport, *parts.panel, 4);
    QSignalSpy done(&probe, &LatencyProbe::done);
    probe.start();
    QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 60000);
    const QJsonObject json = QJsonDocument::fromJson(done.at(0).at(0).toString().toUtf8()).object();
    QCOMPARE(json["steps"].toInt(), 4);
    QCOMPARE(json["measurements"].toInt(), parts.session.count());
    const QJsonObject rest = json["fromRest"].toObject(), burst = json["whilePredicting"].toObject();
    QVERIFY(rest["moves"].toInt() >= 2);
    QVERIFY(burst["moves"].toInt() >= 2);
    QVERIFY(rest["firstFrameMedianMs"].toDouble() >= 0);
    QVERIFY(rest["finalFrameMedianMs"].toDouble() >= rest["firstFrameMedianMs"].toDouble());
    QVERIFY(burst["finalFrameMedianMs"].toDouble() >= 0);
    // At least one final frame per step (a burst's earlier moves may finish in between).
    QVERIFY(probe.log().finalFrame.size() >= std::size_t(4));
    QVERIFY(json["predictions"].toObject()["completed"].toInt() >= 4);
    // The worker's time for the bodies shown is part of what the final frame waited for.
    QCOMPARE(probe.log().prediction.size(), probe.log().finalFrame.size());
    const double compute = json["predictions"].toObject()["computeMedianMs"].toDouble();
    const std::vector<double>& finals = probe.log().finalFrame;
    QVERIFY(compute > 0 && compute <= *std::max_element(finals.begin(), finals.end()));
  }
};

QTEST_MAIN(AutomationTest)
#include "AutomationTest.moc"
