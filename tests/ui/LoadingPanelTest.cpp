// The panel the window shows while a model loads (under xvfb-run): what it says, the rate and
// time left once there is enough to go by, and the window showing it over the 3D view while a
// set loads and hiding it when the model is ready.
//
// MENSURA_FIRST_START_SCREENSHOT=PNG also runs a real first start (the built-in population on an
// empty cache, about a minute) and saves the window while the panel says how long is left: the
// picture to look at when the panel changes.
#include "ui/LoadingPanel.h"

#include "TestPopulation.h"
#include "TestWindow.h"
#include "core/io/TrainingSetFile.h"
#include "ui/MainWindow.h"
#include "ui/SurfaceFormat.h"
#include "ui/Viewport.h"

#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace mensura;
using namespace mensura::ui;

class LoadingPanelTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

public:
  static void initMain() {
    ui::setDefaultSurfaceFormat();
    QStandardPaths::setTestModeEnabled(true);
  }

private slots:
  void saysWhatItDoesAndHowLongIsLeft() {
    QWidget over;
    over.resize(800, 600);
    over.show();
    LoadingPanel panel(&over);
    QVERIFY(!panel.isVisible());
    panel.begin("Preparing the built-in population", "Only the first start.");
    QVERIFY(panel.isVisible());
    QVERIFY(panel.text().startsWith("Preparing the built-in population\nOnly the first start."));
    panel.progress("Generating the built-in bodies", 0, 200);
    QVERIFY2(panel.text().contains("Generating the built-in bodies"), qPrintable(panel.text()));
    QVERIFY2(panel.text().contains("0 of 200"), qPrintable(panel.text()));
    QVERIFY(!panel.text().contains("left")); // nothing to estimate from yet
    QTest::qWait(400);
    panel.progress("Generating the built-in bodies", 20, 200);
    QVERIFY2(panel.text().contains("20 of 200"), qPrintable(panel.text()));
    QVERIFY2(panel.text().contains("per second, about") && panel.text().contains("left"),
             qPrintable(panel.text()));
    // A new step starts its own estimate; a step without a count shows no bar figure.
    panel.progress("Training: pca", 0, 1);
    QVERIFY(!panel.text().contains("left"));
    QVERIFY(panel.geometry().center().x() > 350 && panel.geometry().center().x() < 450);
    panel.end();
    QVERIFY(!panel.isVisible());
  }

  void theWindowShowsItWhileASetLoads() {
    const QString set = dir_.filePath("set");
    writeTrainingSet(set.toStdString(), test::testPopulation(20));
    const auto window = test::shownWindow();
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    QSignalSpy ready(window.get(), &MainWindow::modelReady);
    window->openModelSource({ModelSource::Kind::TrainingSet, set});
    QVERIFY(window->loadingPanel()->isVisible());
    QVERIFY(window->loadingPanel()->parentWidget() == window->viewport());
    QVERIFY2(window->loadingPanel()->text().startsWith("Opening " + QDir::toNativeSeparators(set)),
             qPrintable(window->loadingPanel()->text()));
    QTRY_VERIFY_WITH_TIMEOUT(ready.count() == 1, 60000);
    QVERIFY(!window->loadingPanel()->isVisible());
    QTRY_VERIFY_WITH_TIMEOUT(window->session().worker().idle(), 20000);
  }

  void aRealFirstStart() {
    const QString shot = qEnvironmentVariable("MENSURA_FIRST_START_SCREENSHOT");
    if (shot.isEmpty()) QSKIP("set MENSURA_FIRST_START_SCREENSHOT=PNG to run a real first start");
    const auto window = test::shownWindow({1400, 860});
    window->loader().setCacheDirectory(dir_.filePath("empty-cache"));
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    QSignalSpy ready(window.get(), &MainWindow::modelReady);
    window->openModelSource({ModelSource::Kind::BuiltIn, {}});
    QVERIFY(window->loadingPanel()->text().startsWith("Preparing the built-in population"));
    QTRY_VERIFY_WITH_TIMEOUT(window->loadingPanel()->text().contains("left"), 300000);
    QTest::qWait(1500); // a few more bodies, so the estimate has settled
    QVERIFY(window->grab().toImage().save(shot));
    qInfo("%s\n-> %s", qPrintable(window->loadingPanel()->text()), qPrintable(shot));
    QTRY_VERIFY_WITH_TIMEOUT(ready.count() == 1, 900000);
    QVERIFY(!window->loadingPanel()->isVisible());
  }
};

QTEST_MAIN(LoadingPanelTest)
#include "LoadingPanelTest.moc"
