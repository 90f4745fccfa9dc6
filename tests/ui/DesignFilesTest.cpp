// The designer's files without the main window (under xvfb-run, for the viewport): a CSV row
// gives the same targets as `predict --csv` (core's targetsFromCsvRow), as one undo step; a
// failing file operation is one failed() naming the file, never an exception; designs round
// trip and name their file; screenshots are PNGs of the view.
#include "ui/DesignFiles.h"

#include "LoadedTestModel.h"
#include "core/io/CsvTable.h"
#include "core/io/MeasurementTargetsFile.h"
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
  return test::loadedTestModel();
}

void writeText(const QString& path, const QByteArray& text) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(text);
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
  int stature_ = -1, waist_ = -1, hip_ = -1;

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
    waist_ = set.indexOf("waist_circumference");
    hip_ = set.indexOf("hip_circumference");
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

  // The designer reads a row as the CLI does: ANSUR II columns only (a column named like the
  // measurement is not one), blank cells left unset, one undo step for the whole row.
  void aCsvRowGivesTheTargetsOfPredictCsv() {
    const QString path = dir_.filePath("people.csv");
    writeText(path, "subjectid,stature,waistcircumference,hip_circumference\n"
                    "1,1700,,990\n2,1820,910,1000\n");
    QVERIFY(files_->importMeasurements(path, 0));
    QCOMPARE(session_->targets()[std::size_t(stature_)], std::optional<double>(1700.0));
    QVERIFY(!session_->targets()[std::size_t(waist_)]); // blank: not measured
    QVERIFY(!session_->targets()[std::size_t(hip_)]);   // not an ANSUR II column
    const Targets core = targetsFromCsvRow(CsvTable::read(path.toStdString()), 0,
                                           session_->model().measurementSet,
                                           &session_->model().measurementStatistics);
    QCOMPARE(session_->targets(), core);
    QCOMPARE(session_->undoStack()->count(), 1);
    session_->undoStack()->undo();
    QVERIFY(!session_->targets()[std::size_t(stature_)]);
  }

  void anImplausibleCellIsRefusedWithItsFileAndColumn() {
    const QString path = dir_.filePath("absurd.csv");
    writeText(path, "stature,waistcircumference\n17000,900\n");
    QSignalSpy failed(files_.get(), &DesignFiles::failed);
    QVERIFY(!files_->importMeasurements(path, 0));
    QCOMPARE(failed.count(), 1);
    const QString message = failed.at(0).at(1).toString();
    QVERIFY2(message.contains("absurd.csv") && message.contains("stature"), qPrintable(message));
    QVERIFY(std::none_of(session_->targets().begin(), session_->targets().end(),
                         [](const auto& t) { return t.has_value(); })); // nothing half-imported
  }

  // A design with a 50 m stature is the file's error, named, and changes nothing.
  void aDesignWithAnAbsurdTargetIsRefused() {
    const QString path = dir_.filePath("needle.json");
    writeText(path, "{\"format\": \"mensura-design\", \"version\": 1, \"targets\": "
                    "{\"stature\": 50000, \"waist_circumference\": 800}}");
    QSignalSpy failed(files_.get(), &DesignFiles::failed);
    QVERIFY(!files_->openDesign(path));
    QCOMPARE(failed.count(), 1);
    const QString message = failed.at(0).at(1).toString();
    QVERIFY2(message.contains("needle.json") && message.contains("\"stature\"") &&
                 message.contains("absurd"),
             qPrintable(message));
    QVERIFY(std::none_of(session_->targets().begin(), session_->targets().end(),
                         [](const auto& t) { return t.has_value(); }));
  }

  void aRowThatIsNotThereOrMatchesNothingIsAnError() {
    const QString path = dir_.filePath("other.csv");
    writeText(path, "subjectid,shoesize\n1,42\n");
    QSignalSpy failed(files_.get(), &DesignFiles::failed);
    QVERIFY(!files_->importMeasurements(path, 0));
    QVERIFY(!files_->importMeasurements(path, 5));
    QVERIFY(!files_->importMeasurements(dir_.filePath("missing.csv"), 0));
    QCOMPARE(failed.count(), 3);
    for (int i = 0; i < 3; ++i)
      QVERIFY2(failed.at(i).at(1).toString().contains(".csv"),
               qPrintable(failed.at(i).at(1).toString()));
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
    QVERIFY(!files_->saveDesign(nowhere + "d.json"));
    QVERIFY(!files_->openDesign(dir_.filePath("missing.json")));
    QVERIFY(!files_->exportBody(nowhere + "b.ply", false));
    QVERIFY(!files_->exportReport(nowhere + "r.csv"));
    QVERIFY(!files_->saveScreenshot(nowhere + "s.png"));
    QVERIFY(!files_->saveWindowScreenshot(nowhere + "w.png"));
    QCOMPARE(failed.count(), 6);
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
