// Dropping files onto the designer as a user does (under xvfb-run): what may be dropped, the
// order they open in (a set before a design dropped with it), and the window opening a dropped
// set and the design dropped along with it once the set's model is ready; a dropped reference
// mesh of another topology is refused with a message.
#include "ui/DropOpener.h"

#include "TestPopulation.h"
#include "TestWindow.h"
#include "core/io/MeshFile.h"
#include "core/io/TrainingSetFile.h"
#include "ui/Design.h"
#include "ui/MainWindow.h"
#include "ui/SurfaceFormat.h"

#include <QDropEvent>
#include <QMimeData>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace mensura;
using namespace mensura::ui;

namespace {
std::unique_ptr<QMimeData> urls(const QStringList& paths) {
  auto data = std::make_unique<QMimeData>();
  QList<QUrl> list;
  for (const QString& p : paths) list << QUrl::fromLocalFile(p);
  data->setUrls(list);
  return data;
}

// Delivers a drag-enter and a drop of `data` at the window's centre; returns whether the
// drag was accepted.
bool drop(QWidget* window, const QMimeData* data) {
  const QPoint centre = window->rect().center();
  QDragEnterEvent enter(centre, Qt::CopyAction, data, Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(window, &enter);
  if (!enter.isAccepted()) return false;
  QDropEvent dropped(QPointF(centre), Qt::CopyAction, data, Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(window, &dropped);
  return dropped.isAccepted();
}
} // namespace

class DropOpenerTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString set_, design_;

public:
  static void initMain() {
    ui::setDefaultSurfaceFormat();
    QStandardPaths::setTestModeEnabled(true);
  }

private slots:
  void initTestCase() {
    set_ = dir_.filePath("set");
    writeTrainingSet(set_.toStdString(), test::testPopulation(12));
    design_ = dir_.filePath("tall.mensura-design.json");
    Design design;
    design.targets["stature"] = 1800.0;
    writeDesignFile(design_.toStdString(), design);
  }

  void onlyOpenableLocalFilesAreTaken() {
    const auto data = urls({design_, dir_.filePath("notes.txt"), set_});
    QCOMPARE(DropOpener::openablePaths(data.get()), (QStringList{set_, design_}));
    QMimeData web;
    web.setUrls({QUrl("https://example.org/body.ply")});
    QVERIFY(DropOpener::openablePaths(&web).isEmpty());
    QVERIFY(DropOpener::openablePaths(nullptr).isEmpty());
  }

  void aDroppedSetOpensAndThenItsDesign() {
    const auto window = test::shownWindow();
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    QSignalSpy ready(window.get(), &MainWindow::modelReady);
    const auto data = urls({design_, set_});
    QVERIFY(drop(window.get(), data.get()));
    QTRY_VERIFY_WITH_TIMEOUT(ready.count() == 1, 60000);
    QVERIFY(window->windowTitle().contains(QDir::toNativeSeparators(set_)));
    const int stature = window->session().model().measurementSet.indexOf("stature");
    QTRY_VERIFY_WITH_TIMEOUT(window->session().targets()[std::size_t(stature)].has_value(), 10000);
    QCOMPARE(*window->session().targets()[std::size_t(stature)], 1800.0);
    QVERIFY(window->windowTitle().contains("tall.mensura-design.json"));

    // A mesh of another topology, dropped as a reference: refused, saying why.
    const QString other = dir_.filePath("other.ply");
    writeMesh(other.toStdString(), cappedCylinder(100.0, 1000.0, 8, 3));
    QSignalSpy errors(window.get(), &MainWindow::errorReported);
    const auto mesh = urls({other});
    QVERIFY(drop(window.get(), mesh.get()));
    QCOMPARE(errors.count(), 1);
    QVERIFY2(errors.at(0).at(0).toString().contains("same topology"),
             qPrintable(errors.at(0).at(0).toString()));
    QTRY_VERIFY_WITH_TIMEOUT(window->session().worker().idle(), 20000);
  }

  void somethingElseIsNotAccepted() {
    QWidget widget;
    int opened = 0;
    new DropOpener(&widget, [&](const QString&) { ++opened; });
    QVERIFY(widget.acceptDrops());
    const auto data = urls({dir_.filePath("notes.txt")});
    QVERIFY(!drop(&widget, data.get()));
    QCOMPARE(opened, 0);
  }
};

QTEST_MAIN(DropOpenerTest)
#include "DropOpenerTest.moc"
