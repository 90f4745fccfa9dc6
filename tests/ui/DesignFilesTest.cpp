// The designer's files without the main window (under xvfb-run, for the viewport): a failing
// file operation is one failed() naming the file, never an exception; designs round trip and
// name their file; screenshots are PNGs of the view.
#include "ui/DesignFiles.h"

#include "TestPopulation.h"
#include "ui/BodyView.h"
#include "ui/SurfaceFormat.h"
#include "ui/Viewport.h"

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QVBoxLayout>
#include <QtTest>

using namespace mensura;
using namespace mensura::ui;

namespace {
const LoadedModel& loaded() {
  static const LoadedModel m = prepareModel(test::testModel(), "test population");
  return m;
}

} // namespace

class DesignFilesTest : public QObject {
  Q_OBJECT
public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private:
  QTemporaryDir dir_;
  std::unique_ptr<QWidget> window_;
  Viewport* viewport_ = nullptr;
  std::unique_ptr<DesignSession> session_;
  std::unique_ptr<DesignFiles> files_;
  int stature_ = -1;

  void waitForFinal() { QTRY_VERIFY_WITH_TIMEOUT(session_->isFinal(), 20000); }

private slots:
  void initTestCase() {
    window_ = std::make_unique<QWidget>();
    auto* layout = new QVBoxLayout(window_.get());
    viewport_ = new Viewport(window_.get());
    layout->addWidget(viewport_);
    window_->resize(400, 500);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    session_ = std::make_unique<DesignSession>();
    session_->setModel(loaded());
    viewport_->scene().setMesh(meanShape(*loaded().model), loaded().model->faces);
    files_ = std::make_unique<DesignFiles>(*session_, *viewport_, *window_);
    const MeasurementSet& set = session_->model().measurementSet;
    stature_ = set.indexOf("stature");
    waitForFinal();
  }
  void init() {
    session_->resetAll();
    session_->undoStack()->clear();
  }
  void cleanupTestCase() {
    files_.reset();
    session_.reset();
    window_.reset();
  }

  void designsRoundTripAndNameTheirFile() {
    session_->setTarget(stature_, 1750.0);
    const QString path = dir_.filePath("d.mensura-design.json");
    QSignalSpy named(files_.get(), &DesignFiles::designFileChanged);
    QSignalSpy used(files_.get(), &DesignFiles::fileUsed);
    QVERIFY(files_->saveDesign(path));
    QVERIFY(session_->undoStack()->isClean());
    QCOMPARE(files_->designFile(), path);
    session_->resetAll();
    QVERIFY(files_->openDesign(path));
    QCOMPARE(session_->targets()[std::size_t(stature_)], std::optional<double>(1750.0));
    QCOMPARE(named.count(), 2);
    QCOMPARE(used.count(), 2);
    QCOMPARE(used.at(0).at(0).toString(), QString("design"));
    waitForFinal();
  }

  // Every operation reports a failure the same way: false, and one failed() naming the file.
  void failuresAreReportedNotThrown() {
    waitForFinal();
    const QString nowhere = dir_.filePath("no/such/folder/");
    QSignalSpy failed(files_.get(), &DesignFiles::failed);
    QVERIFY(!files_->importMeasurements(dir_.filePath("missing.csv"), 0));
    QVERIFY(!files_->saveDesign(nowhere + "d.json"));
    QVERIFY(!files_->openDesign(dir_.filePath("missing.json")));
    QVERIFY(!files_->exportBody(nowhere + "b.ply", false));
    QVERIFY(!files_->exportReport(nowhere + "r.csv"));
    QVERIFY(!files_->saveScreenshot(nowhere + "s.png"));
    QVERIFY(!files_->saveWindowScreenshot(nowhere + "w.png"));
    QCOMPARE(failed.count(), 7);
    for (const QList<QVariant>& f : failed)
      QVERIFY2(f.at(1).toString().contains(dir_.path()), qPrintable(f.at(1).toString()));
  }

  void screenshotsArePngsOfTheView() {
    waitForFinal();
    QTest::qWait(100);
    const QString view = dir_.filePath("view.png"), whole = dir_.filePath("window.png");
    QVERIFY(files_->saveScreenshot(view));
    QVERIFY(files_->saveWindowScreenshot(whole));
    QCOMPARE(QImage(view).size(), viewport_->size() * viewport_->devicePixelRatio());
    QCOMPARE(QImage(whole).size(), window_->size() * window_->devicePixelRatio());
  }
};

QTEST_MAIN(DesignFilesTest)
#include "DesignFilesTest.moc"
