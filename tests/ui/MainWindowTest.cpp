// The designer as a user drives it (under xvfb-run): sliders moved with QTest give bodies that
// meet them, rapid moves coalesce, files written load back, screenshots show the body and the
// colour map, a bad training set is a dialog, and undo/redo restore values.
#include "ui/MainWindow.h"

#include "LoadedTestModel.h"
#include "core/io/Json.h"
#include "core/io/MeshFile.h"
#include "core/io/TrainingSetFile.h"
#include "ui/BodyView.h"
#include "ui/DesignFiles.h"
#include "ui/DisplayValue.h"
#include "ui/ErrorTable.h"
#include "ui/ManikinDialog.h"
#include "ui/Presets.h"
#include "ui/MeasurementPanel.h"
#include "ui/RecoveryFile.h"
#include "ui/SurfaceFormat.h"
#include "ui/Viewport.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QAction>
#include <QDoubleSpinBox>
#include <QScrollBar>
#include <QTableWidget>
#include <QWheelEvent>
#include <QFile>
#include <QLabel>
#include <QMessageBox>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolButton>
#include <QtTest>

using namespace mensura;
using namespace mensura::ui;

namespace {
const LoadedModel& loaded() {
  return test::loadedTestModel();
}

// Pixels that are clearly red or clearly blue (the diverging map's ends).
std::pair<int, int> redAndBlue(const QImage& image) {
  int red = 0, blue = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      red += c.red() > c.blue() + 60 && c.red() > c.green() + 40;
      blue += c.blue() > c.red() + 60;
    }
  return {red, blue};
}

int distinctColours(const QImage& image) {
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 3)
    for (int x = 0; x < image.width(); x += 3) colours.insert(image.pixel(x, y));
  return int(colours.size());
}
} // namespace

class MainWindowTest : public QObject {
  Q_OBJECT
public:
  static void initMain() {
    ui::setDefaultSurfaceFormat();
    QStandardPaths::setTestModeEnabled(true); // settings and caches of the test's own
  }

private:
  std::unique_ptr<MainWindow> window_;
  QTemporaryDir dir_;
  int waist_ = -1, stature_ = -1;

  DesignSession& session() { return window_->session(); }
  MeasurementRow* row(int i) { return window_->measurementPanel()->row(i); }
  void waitForFinal() {
    QTRY_VERIFY_WITH_TIMEOUT(session().isFinal(), 20000);
    QCoreApplication::processEvents();
  }
  double measured(int i) { return test::testMeasurer().measure(i, session().result()->result.vertices); }

  // Runs `action`, expecting it to open a modal message box; returns the box's text.
  QString dialogTextOf(const std::function<void()>& action) {
    QString text;
    QTimer poll;
    poll.setInterval(20);
    connect(&poll, &QTimer::timeout, this, [&] {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
        text = box->text();
        box->accept();
      }
    });
    poll.start();
    action();
    QElapsedTimer waited;
    waited.start();
    while (text.isEmpty() && waited.elapsed() < 20000) QTest::qWait(20);
    return text;
  }

private slots:
  void initTestCase() {
    QSettings().clear();
    window_ = std::make_unique<MainWindow>();
    window_->resize(1200, 800);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    session().setModel(loaded());
    waist_ = session().model().measurementSet.indexOf("waist_circumference");
    stature_ = session().model().measurementSet.indexOf("stature");
    waitForFinal();
  }
  void init() {
    session().resetAll();
    session().undoStack()->clear();
    window_->bodyView().setColourMap(ColourMap::None);
    waitForFinal();
  }
  void cleanupTestCase() { window_.reset(); }

  void sliderGivesABodyWithThatMeasurement() {
    QSlider* slider = row(waist_)->slider();
    slider->setFocus();
    QTest::keyClick(slider, Qt::Key_PageUp);
    QTest::keyClick(slider, Qt::Key_PageUp);
    const auto target = session().targets()[std::size_t(waist_)];
    QVERIFY(target.has_value());
    QVERIFY(row(waist_)->pinButton()->isChecked()); // moving a slider pins it
    waitForFinal();
    QVERIFY2(std::abs(measured(waist_) - *target) < 1.0,
             qPrintable(QString("measured %1, target %2").arg(measured(waist_)).arg(*target)));
    // The badge and the table report the same, in the display unit.
    QVERIFY(row(waist_)->badge()->text().contains(symbol(session().unit())));
    QCOMPARE(window_->errorTable()->rowCount(), session().count());
  }

  void fiftyRapidChangesCoalesce() {
    const PredictionWorker::Counters before = session().worker().counters();
    QSlider* slider = row(stature_)->slider();
    slider->setFocus();
    for (int i = 0; i < 50; ++i) QTest::keyClick(slider, Qt::Key_Right);
    waitForFinal();
    const PredictionWorker::Counters after = session().worker().counters();
    QCOMPARE(after.requested - before.requested, 50);
    qInfo("50 moves: %d started, %d completed, %d cancelled", after.started - before.started,
          after.completed - before.completed, after.cancelled - before.cancelled);
    // Without coalescing all 50 would complete. A job on the test model takes a few ms, so one
    // completes whenever the GUI thread is descheduled that long between two moves (2 to 4 on
    // a loaded 2-core machine): "a few" is bounded at a fifth of the moves. How many start
    // depends on the machine's speed (on an idle one up to 18, most of them cancelled at once),
    // so only completions are bounded.
    QVERIFY2(after.completed - before.completed <= 10,
             qPrintable(QString("%1 predictions completed").arg(after.completed - before.completed)));
    const double last = *session().targets()[std::size_t(stature_)];
    QCOMPARE(session().result()->result.measurements[std::size_t(stature_)].target, last);
    QVERIFY(std::abs(measured(stature_) - last) < 1.0);
  }

  void typedValuesBeyondTheRangeAreFlaggedNotRefused() {
    const MeasurementRange& r = session().range(waist_);
    QDoubleSpinBox* spin = row(waist_)->spinBox();
    const double beyond = r.high + 3 * r.sd; // mm
    spin->setValue(fromMillimetres(beyond, session().unit()));
    QVERIFY(std::abs(*session().targets()[std::size_t(waist_)] - beyond) < 0.1);
    QCOMPARE(row(waist_)->slider()->value(), sliderSteps); // the slider stops at its end
    QVERIFY(row(waist_)->findChildren<QLabel*>().size() > 0);
    bool flagged = false;
    for (QLabel* l : row(waist_)->findChildren<QLabel*>())
      flagged |= l->isVisible() && l->toolTip().contains("4 SD");
    QVERIFY(flagged);
    waitForFinal(); // and it is predicted, not refused
  }

  void undoAndRedoRestoreValues() {
    QSlider* slider = row(waist_)->slider();
    slider->setFocus();
    QTest::keyClick(slider, Qt::Key_PageUp);
    const auto first = session().targets()[std::size_t(waist_)];
    QTest::keyClick(slider, Qt::Key_PageUp);
    const auto second = session().targets()[std::size_t(waist_)];
    QVERIFY(first && second && *first != *second);
    session().undoStack()->undo();
    QCOMPARE(session().targets()[std::size_t(waist_)], first);
    QCOMPARE(row(waist_)->slider()->value(), slider->value());
    QVERIFY(std::abs(row(waist_)->spinBox()->value() - fromMillimetres(*first, session().unit())) < 0.01);
    session().undoStack()->undo();
    QVERIFY(!session().targets()[std::size_t(waist_)]);
    QVERIFY(!row(waist_)->pinButton()->isChecked());
    session().undoStack()->redo();
    session().undoStack()->redo();
    QCOMPARE(session().targets()[std::size_t(waist_)], second);
    waitForFinal();
    QVERIFY(std::abs(measured(waist_) - *second) < 1.0);
  }

  void unpinAndResetRestoreInference() {
    session().setTarget(waist_, 900.0);
    waitForFinal();
    QTest::mouseClick(row(waist_)->resetButton(), Qt::LeftButton);
    QVERIFY(!session().targets()[std::size_t(waist_)]);
    waitForFinal();
    QVERIFY(session().result()->result.measurements[std::size_t(waist_)].inferred);
    QTest::mouseClick(row(waist_)->pinButton(), Qt::LeftButton); // pins the shown value
    QVERIFY(session().targets()[std::size_t(waist_)].has_value());
  }

  void exportedBodiesLoadBack() {
    session().setTarget(waist_, session().range(waist_).mean * 1.1);
    waitForFinal();
    for (const QString name : {"body.ply", "body.obj"}) {
      const QString path = dir_.filePath(name);
      QVERIFY(window_->files().exportBody(path, false));
      const TriangleMesh back = readMesh(path.toStdString());
      QCOMPARE(back.vertexCount(), session().model().vertexCount());
      QCOMPARE(back.faces, session().model().faces);
      QVERIFY((back.vertices - session().result()->result.vertices).cwiseAbs().maxCoeff() < 1e-3);
    }
    window_->bodyView().setColourMap(ColourMap::DistanceToMean);
    const QString coloured = dir_.filePath("coloured.ply");
    QVERIFY(window_->files().exportBody(coloured, true));
    const MeshContents contents = readMeshContents(coloured.toStdString());
    QCOMPARE(int(contents.colours.rows()), session().model().vertexCount());
    QVERIFY(contents.colours.cast<int>().colwise().maxCoeff().maxCoeff() > 0);
  }

  void reportsAreWritten() {
    session().setTarget(waist_, 850.0);
    waitForFinal();
    const QString csv = dir_.filePath("report.csv"), json = dir_.filePath("report.json");
    QVERIFY(window_->files().exportReport(csv));
    QVERIFY(window_->files().exportReport(json));
    QFile f(csv);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QStringList lines = QString(f.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), session().count() + 1);
    QVERIFY(lines[0].startsWith("measurement,label,source,unit"));
    QVERIFY(lines.filter("waist_circumference,").first().contains(",set," + QString(symbol(session().unit())) + ","));
    QVERIFY(lines.filter("body_mass,").first().contains(",kg,")); // a mass is never in cm
    // The JSON is core's prediction report, with the design.
    const JsonDocument doc = readJsonFile(json.toStdString());
    QCOMPARE(doc.root().get("format").asString(), std::string("mensura-report"));
    QCOMPARE(doc.root().get("version").asNumber(), 2.0);
    QVERIFY(doc.root().get("design").has("targets"));
    const JsonNode rows = doc.root().get("measurements");
    QCOMPARE(int(rows.size()), session().count());
    QCOMPARE(rows.at(std::size_t(waist_)).get("source").asString(), std::string("set"));
    QCOMPARE(rows.at(std::size_t(waist_)).get("target").asNumber(), 850.0);
  }

  void designsRoundTrip() {
    session().setTarget(waist_, 830.0);
    session().setTarget(stature_, 1750.0);
    const QString path = dir_.filePath("d.mensura-design.json");
    QVERIFY(window_->files().saveDesign(path));
    session().resetAll();
    QVERIFY(window_->files().openDesign(path));
    QCOMPARE(session().targets()[std::size_t(waist_)], std::optional<double>(830.0));
    QCOMPARE(session().targets()[std::size_t(stature_)], std::optional<double>(1750.0));
    waitForFinal();
  }

  void csvRowsImport() {
    const QString path = dir_.filePath("people.csv");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("subjectid,stature,waistcircumference\n1,1700,800\n2,1820,910\n");
    f.close();
    QVERIFY(window_->files().importMeasurements(path, 1));
    QCOMPARE(session().targets()[std::size_t(stature_)], std::optional<double>(1820.0));
    QCOMPARE(session().targets()[std::size_t(waist_)], std::optional<double>(910.0));
    session().undoStack()->undo(); // one step
    QVERIFY(!session().targets()[std::size_t(stature_)]);
    window_->setInteractive(false); // a missing row is an error, reported (not a crash)
    QVERIFY(!window_->files().importMeasurements(path, 7));
    QVERIFY(window_->lastError().contains("people.csv"));
    window_->setInteractive(true);
  }

  void screenshotShowsTheBodyAndTheMap() {
    window_->bodyView().setOverlaysVisible(false); // their blue would count as the map's
    QTest::qWait(100);
    const QString plain = dir_.filePath("plain.png");
    QVERIFY(window_->files().saveScreenshot(plain));
    const QImage a(plain);
    QVERIFY(!a.isNull());
    QCOMPARE(a.size(), window_->viewport()->size() * window_->viewport()->devicePixelRatio());
    QVERIFY(distinctColours(a) > 50); // a shaded body, not a blank frame
    const auto [red0, blue0] = redAndBlue(a);

    session().setTarget(waist_, session().range(waist_).mean + 3 * session().range(waist_).sd);
    waitForFinal();
    window_->bodyView().setColourMap(ColourMap::DistanceToMean);
    QTest::qWait(100);
    const QString mapped = dir_.filePath("mapped.png");
    QVERIFY(window_->files().saveScreenshot(mapped));
    const auto [red, blue] = redAndBlue(QImage(mapped));
    // A wider waist than the mean body's: red on the body (outside), and the scale's blue end.
    QVERIFY2(red > red0 + 500, qPrintable(QString("red %1 (before %2)").arg(red).arg(red0)));
    QVERIFY2(blue > blue0 + 100, qPrintable(QString("blue %1 (before %2)").arg(blue).arg(blue0)));
    window_->bodyView().setOverlaysVisible(true);
  }

  void pinnedReferenceIsZeroDistance() {
    window_->bodyView().pinReference();
    QCOMPARE(window_->bodyView().colourMap(), ColourMap::DistanceToReference);
    const std::vector<render::Rgb> colours = window_->viewport()->scene().vertexColours();
    // The body against itself: every vertex the map's centre colour.
    for (const render::Rgb& c : colours) QCOMPARE(c, render::divergingColour(0.0, 1.0));
  }

  void pickingAMeasurementFocusesItsRow() {
    emit window_->viewport()->measurementPicked(stature_);
    // (Without a window manager the window may not be active: ask where its focus is.)
    QTRY_COMPARE(window_->focusWidget(), static_cast<QWidget*>(row(stature_)->spinBox()));
    QCOMPARE(window_->viewport()->scene().highlight(), stature_);
  }

  void unitSwitchIsRemembered() {
    session().setUnit(LengthUnit::Inch);
    QVERIFY(row(waist_)->spinBox()->suffix().contains("in"));
    QCOMPARE(QSettings().value("unit").toString(), QString("in"));
    session().setUnit(LengthUnit::Millimetre);
    QVERIFY(row(waist_)->spinBox()->suffix().contains("mm"));
  }

  void badTrainingSetIsADialogNotACrash() {
    // A manifest that names a subject file that is not there.
    const QString set = dir_.filePath("bad-set");
    QDir().mkpath(set);
    writeTrainingSet(set.toStdString(), test::testPopulation(3));
    QVERIFY(QFile::remove(QDir(set).filePath("subjects/s2.ply")));
    const auto* before = &session().model();
    const QString text = dialogTextOf([&] { window_->openModelSource({ModelSource::Kind::TrainingSet, set}); });
    QVERIFY2(text.contains("s2.ply"), qPrintable(text));
    QCOMPARE(&session().model(), before); // the old model is still there
    // And a folder that is not a training set at all.
    const QString text2 = dialogTextOf([&] { window_->openModelSource({ModelSource::Kind::TrainingSet, dir_.path()}); });
    QVERIFY2(text2.contains("manifest.json"), qPrintable(text2));
  }

  // After a kill -9 the recovery file is still there: a new window offers it, restores it on
  // Restore, autosaves the following edits and removes the file on a clean close.
  void aLeftOverDesignIsOfferedAndRestored() {
    QTemporaryDir folder;
    QString leftPath;
    {
      RecoveryFile crashed(folder.path());
      Design d = session().design();
      d.targets = {{"stature", 1800.0}, {"waist_circumference", 880.0}};
      crashed.save(d, dir_.filePath("lost.mensura-design.json"));
      leftPath = crashed.path();
    } // no discard(): as after a kill -9
    MainWindow second;
    second.resize(900, 600);
    second.show();
    second.session().setModel(loaded());
    bool offered = false;
    QTimer answer;
    answer.setInterval(20);
    connect(&answer, &QTimer::timeout, this, [&] {
      for (QWidget* w : QApplication::topLevelWidgets())
        if (auto* box = qobject_cast<QMessageBox*>(w);
            box && box->isVisible() && box->objectName() == "recoveryOffer") {
          offered = true;
          for (QAbstractButton* b : box->buttons())
            if (b->text() == "Restore") b->click();
        }
    });
    answer.start();
    second.enableRecovery(folder.path());
    answer.stop();
    QVERIFY(offered);
    QCOMPARE(second.recovery()->file().path(), leftPath); // the dead session's slot
    QCOMPARE(second.session().targets()[std::size_t(stature_)], std::optional<double>(1800.0));
    QCOMPARE(second.session().targets()[std::size_t(waist_)], std::optional<double>(880.0));
    QVERIFY(second.windowTitle().contains("lost.mensura-design.json"));
    QTRY_VERIFY_WITH_TIMEOUT(second.session().isFinal(), 20000);
    QVERIFY(std::abs(test::testMeasurer().measure(stature_, second.session().result()->result.vertices) -
                     1800.0) < 1.0);

    second.session().setTarget(waist_, 900.0);
    QTRY_COMPARE_WITH_TIMEOUT(
        RecoveryFile::read(leftPath).design.targets.at("waist_circumference"), 900.0,
        4 * Autosave::delayMs);
    second.setInteractive(false); // no "save the design?" question
    second.close();
    QVERIFY(!QFile::exists(leftPath));
    QTRY_VERIFY_WITH_TIMEOUT(second.session().worker().idle(), 20000);
  }

  // The wheel over a slider or spin box that has no focus scrolls the list and edits nothing.
  void wheelOverARowScrollsTheListAndChangesNothing() {
    window_->resize(900, 360); // a list taller than its dock
    QCoreApplication::processEvents();
    MeasurementPanel* panel = window_->measurementPanel();
    QScrollBar* bar = panel->verticalScrollBar();
    QTRY_VERIFY(bar->maximum() > 0);
    bar->setValue(0);
    window_->viewport()->setFocus();
    const Targets before = session().targets();
    QWidget* widgets[] = {row(stature_)->slider(), row(stature_)->spinBox()};
    for (QWidget* w : widgets) {
      QVERIFY(!w->hasFocus());
      const int scrolled = bar->value();
      const QPoint centre = w->rect().center();
      QWheelEvent wheel(centre, w->mapToGlobal(centre), QPoint(), QPoint(0, -120), Qt::NoButton,
                        Qt::NoModifier, Qt::NoScrollPhase, false);
      QApplication::sendEvent(w, &wheel);
      QCOMPARE(session().targets(), before); // nothing pinned, nothing moved
      QVERIFY2(bar->value() > scrolled, qPrintable(QString("%1 -> %2").arg(scrolled).arg(bar->value())));
      bar->setValue(0);
    }
    // Once clicked (focused), the slider takes the wheel.
    QSlider* slider = row(stature_)->slider();
    QApplication::setActiveWindow(window_.get()); // no window manager under xvfb
    slider->setFocus();
    QTRY_VERIFY(slider->hasFocus());
    QWheelEvent wheel(slider->rect().center(), slider->mapToGlobal(slider->rect().center()), QPoint(),
                      QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(slider, &wheel);
    QVERIFY(session().targets()[std::size_t(stature_)].has_value());
    window_->resize(1200, 800);
    waitForFinal();
  }

  void redoByBothShortcutsAndCtrlPIsNotTheScreenshot() {
    QAction* redo = nullptr;
    for (QAction* a : window_->findChildren<QAction*>()) {
      QVERIFY2(!a->shortcuts().contains(QKeySequence("Ctrl+P")), qPrintable(a->text()));
      if (a->text().contains("Redo")) redo = a;
    }
    QVERIFY(redo);
    QVERIFY(redo->shortcuts().contains(QKeySequence("Ctrl+Shift+Z")));
    QVERIFY(redo->shortcuts().contains(QKeySequence("Ctrl+Y")));
    QApplication::setActiveWindow(window_.get());
    window_->viewport()->setFocus();
    for (const QKeyCombination key : {QKeyCombination(Qt::ControlModifier, Qt::Key_Y),
                                      QKeyCombination(Qt::ControlModifier | Qt::ShiftModifier, Qt::Key_Z)}) {
      session().setTarget(waist_, 870.0);
      session().undoStack()->undo();
      QVERIFY(!session().targets()[std::size_t(waist_)]);
      QTest::keyClick(window_.get(), key.key(), key.keyboardModifiers());
      QCOMPARE(session().targets()[std::size_t(waist_)], std::optional<double>(870.0));
    }
    waitForFinal();
  }

  // Auto-frame: a body larger than the view's framing is framed again; off, it is left cut.
  void autoFrameKeepsATallBodyInView() {
    Viewport* view = window_->viewport();
    const double tall = session().range(stature_).high;
    const int hip = session().model().measurementSet.indexOf("hip_circumference");
    const auto grow = [&] { // taller and wider: whichever side binds the framing is outgrown
      session().setTarget(stature_, tall);
      session().setTarget(waist_, session().range(waist_).high);
      session().setTarget(hip, session().range(hip).high);
    };
    view->setAutoFrame(false);
    view->resetView();
    waitForFinal();
    QVERIFY(view->framingShare() <= 1.0);
    const double before = view->framingShare();
    grow();
    waitForFinal();
    qInfo("framing share %.3f before, %.3f after", before, view->framingShare());
    QVERIFY2(view->framingShare() > 1.0, qPrintable(QString::number(view->framingShare())));
    view->setAutoFrame(true);
    QVERIFY(view->framingShare() <= 1.0 && view->framingShare() > 0.5);
    session().resetAll();
    waitForFinal();
    grow();
    waitForFinal();
    QVERIFY2(view->framingShare() <= 1.0 && view->framingShare() > 0.5,
             qPrintable(QString::number(view->framingShare())));
    // A screenshot frames the body whatever the camera did.
    view->setAutoFrame(false);
    view->scene().renderer()->GetActiveCamera()->Dolly(3.0); // three times closer
    QVERIFY(view->framingShare() > 1.0);
    QVERIFY(window_->files().saveScreenshot(dir_.filePath("framed.png")));
    QVERIFY(view->framingShare() <= 1.0);
    view->setAutoFrame(true);
  }

  // The table: full names, the error in the display unit, never "-0.0", a click goes to the row.
  void theErrorTableReadsAsItShould() {
    session().setUnit(LengthUnit::Centimetre);
    session().setTarget(waist_, 880.0);
    waitForFinal();
    ErrorTable* table = window_->errorTable();
    QVERIFY(table->horizontalHeaderItem(ErrorTable::ErrorMm)->text().contains("cm"));
    for (int r = 0; r < table->rowCount(); ++r) {
      // Every cell fits its column (widths are measured once per refresh, after the fill).
      for (int c = 0; c < ErrorTable::ColumnCount; ++c) {
        const QString text = table->item(r, c)->text();
        QVERIFY2(table->columnWidth(c) >= table->fontMetrics().horizontalAdvance(text),
                 qPrintable(text));
      }
      for (const int c : {int(ErrorTable::ErrorMm), int(ErrorTable::ErrorPercent)}) {
        const QString text = table->item(r, c)->text();
        QVERIFY2(!QRegularExpression("^[-\\x{2212}]0[.,]0*$").match(text).hasMatch(), qPrintable(text));
      }
    }
    const int r = table->rowOf(stature_);
    table->scrollToItem(table->item(r, 0));
    const QRect cell = table->visualItemRect(table->item(r, ErrorTable::Target));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    QTRY_COMPARE(window_->focusWidget(), static_cast<QWidget*>(row(stature_)->spinBox()));
    session().setUnit(LengthUnit::Millimetre);
  }

  // After Enter in a spin box the badge says at once that the new value is being predicted.
  void theBadgeNeverShowsAStaleError() {
    session().setTarget(waist_, 880.0);
    waitForFinal();
    QVERIFY(!row(waist_)->badge()->text().contains("predicting"));
    row(waist_)->spinBox()->setValue(fromMillimetres(900.0, session().unit())); // Enter
    QVERIFY2(row(waist_)->badge()->text().contains("predicting"), qPrintable(row(waist_)->badge()->text()));
    waitForFinal();
    QVERIFY(!row(waist_)->badge()->text().contains("predicting"));
  }

  // The weight: typed in kg, met by the body, in lb with inches, and its BMI beside it, which
  // follows the stature.
  void theWeightIsMetAndShowsItsBodyMassIndex() {
    const int mass = session().indexOf("body_mass");
    QVERIFY(mass >= 0);
    MeasurementRow* weight = row(mass);
    QVERIFY(weight->bodyMassIndexLabel());
    QVERIFY(!row(stature_)->bodyMassIndexLabel());
    session().setTarget(stature_, 1800.0);
    const double kg = session().range(mass).mean * 1.02;
    weight->spinBox()->setFocus();
    weight->spinBox()->setValue(kg);
    QCOMPARE(weight->spinBox()->suffix(), QString(" kg"));
    QVERIFY(session().targets()[std::size_t(mass)].has_value());
    waitForFinal();
    QVERIFY2(std::abs(measured(mass) / kg - 1.0) < 1e-3,
             qPrintable(QString("measured %1 kg, target %2 kg").arg(measured(mass)).arg(kg)));
    QCOMPARE(weight->bodyMassIndexLabel()->text(), formatBodyMassIndex(kg, 1800.0));
    session().setTarget(stature_, 1700.0);
    QCOMPARE(weight->bodyMassIndexLabel()->text(), formatBodyMassIndex(kg, 1700.0));
    session().setUnit(LengthUnit::Inch);
    QCOMPARE(weight->spinBox()->suffix(), QString(" lb"));
    QVERIFY(std::abs(weight->spinBox()->value() - kg / 0.45359237) < 0.06);
    session().setUnit(LengthUnit::Millimetre);
    waitForFinal();
  }

  // Percentiles are of the population's sex in ANSUR II: at the women's mean stature, P50.
  void aSliderShowsItsAnsurPercentile() {
    session().setPopulationSex(AnsurGroup::Female);
    session().setTarget(stature_, 1628.5); // ANSUR II women's mean stature
    const QString text = row(stature_)->percentileLabel()->text();
    const int p = QRegularExpression("P(\\d+)").match(text).captured(1).toInt();
    QVERIFY2(std::abs(p - 50) <= 2, qPrintable(text));
    QVERIFY(text.contains(QString::fromUtf8("\u2013"))); // with ANSUR's minimum and maximum
    session().setPopulationSex(AnsurGroup::Male);
    const int male = QRegularExpression("P(\\d+)").match(row(stature_)->percentileLabel()->text())
                         .captured(1).toInt();
    QVERIFY2(male < 10, qPrintable(row(stature_)->percentileLabel()->text())); // short for a man
    session().setPopulationSex(AnsurGroup::Mixed);
    waitForFinal();
  }

  // A preset sets the stature of that percentile person (one step) and infers the rest.
  void presetsSetThePercentileStature() {
    for (const Preset& p : standardPresets()) {
      window_->applyPreset(p);
      QCOMPARE(session().targets()[std::size_t(stature_)], std::optional<double>(p.statureMm()));
      for (int i = 0; i < session().count(); ++i)
        if (i != stature_) QVERIFY(!session().targets()[std::size_t(i)]);
    }
    QVERIFY(session().undoStack()->undoText().contains("95th percentile man"));
    QVERIFY(std::abs(standardPresets()[5].statureMm() - 1870) < 15); // ANSUR II men's P95
    QVERIFY(std::abs(standardPresets()[0].statureMm() - 1526) < 15); // women's P5
    waitForFinal();
    QVERIFY(std::abs(measured(stature_) - standardPresets()[5].statureMm()) < 1.0);
  }

  // The manikin dialog predicts and writes a family of known size.
  void aManikinFamilyIsPredictedAndWritten() {
    ManikinDialog* dialog = window_->showManikinDialog();
    QVERIFY(dialog);
    const ManikinRequest request = dialog->request(); // of the test model: stature and waist
    QCOMPARE(int(request.keys.size()), 2);
    QTemporaryDir out;
    dialog->setFolder(out.path());
    dialog->setCoverage(0.95);
    QSignalSpy done(dialog, &ManikinDialog::done);
    dialog->start();
    QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 30000);
    QVERIFY2(done.at(0).at(0).toBool(), qPrintable(done.at(0).at(1).toString()));
    QCOMPARE(dialog->table()->rowCount(), 4); // 2 keys: 4 axis ends
    QCOMPARE(dialog->writtenFiles().size(), 5);
    for (const QString& f : dialog->writtenFiles()) QVERIFY2(QFile::exists(f), qPrintable(f));
    dialog->setLayout(ManikinLayout::Corners);
    dialog->start();
    QTRY_COMPARE_WITH_TIMEOUT(done.count(), 2, 30000);
    QCOMPARE(dialog->table()->rowCount(), 4); // 2^2 corners
    dialog->close();
  }

  void aGoodTrainingSetOpensWithProgressAndIsCached() {
    const QString set = dir_.filePath("good-set");
    writeTrainingSet(set.toStdString(), test::testPopulation(12));
    QSignalSpy ready(window_.get(), &MainWindow::modelReady);
    QSignalSpy progress(&window_->loader(), &ModelLoader::progress);
    window_->openModelSource({ModelSource::Kind::TrainingSet, set});
    QTRY_VERIFY_WITH_TIMEOUT(ready.count() == 1, 30000);
    QVERIFY(progress.count() > 0);
    const QString cache = window_->loader().cacheFile({ModelSource::Kind::TrainingSet, set});
    QVERIFY(QFileInfo::exists(cache));
    waitForFinal();
    session().setModel(loaded()); // back to the shared model for the other tests
    waitForFinal();
  }
};

QTEST_MAIN(MainWindowTest)
#include "MainWindowTest.moc"
