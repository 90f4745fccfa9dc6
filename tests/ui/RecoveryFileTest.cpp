// No lost work: the recovery file survives a kill -9 in the middle of autosaving, the next start
// finds it, offers it and restores it; a clean exit leaves nothing; two running windows never
// share a file; the autosave follows the session's edits.
#include "ui/RecoveryFile.h"

#include "TestPopulation.h"
#include "core/common/InputError.h"
#include "ui/DesignSession.h"

#include <QApplication>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <thread>

using namespace mensura;
using namespace mensura::ui;

namespace {

Design designWithStature(double mm) {
  Design d;
  d.model = "test cylinders";
  d.targets = {{"stature", mm}, {"waist_circumference", 800.0}};
  d.parameters.l = 2.5;
  d.unit = LengthUnit::Inch;
  return d;
}

// The child of killedMidAutosave: saves a design with a new stature again and again, printing
// each stature once it is saved, until it is killed.
int runAutosavingChild(const QString& folder) {
  RecoveryFile recovery(folder);
  if (!recovery.isActive()) return 3;
  for (int i = 0;; ++i) {
    recovery.save(designWithStature(1500.0 + i), "/designs/a.mensura-design.json");
    std::printf("%d\n", i);
    std::fflush(stdout);
  }
}

// Answers the next recovery offer with the button whose text is `button`, once it is shown.
void answerOffer(const QString& button, bool* shown) {
  QTimer::singleShot(50, [button, shown] {
    for (QWidget* w : QApplication::topLevelWidgets())
      if (auto* box = qobject_cast<QMessageBox*>(w); box && box->objectName() == "recoveryOffer") {
        *shown = true;
        for (QAbstractButton* b : box->buttons())
          if (b->text() == button) b->click();
        return;
      }
    answerOffer(button, shown); // not shown yet
  });
}

LoadedModel& loadedModel() {
  static LoadedModel model = prepareModel(test::testModel(), "test population");
  return model;
}

} // namespace

class RecoveryFileTest : public QObject {
  Q_OBJECT

private slots:
  void aSessionThatDidNotExitCleanlyLeavesItsDesign() {
    QTemporaryDir dir;
    {
      RecoveryFile crashed(dir.path());
      QVERIFY(crashed.isActive());
      QVERIFY(!crashed.leftOver());
      crashed.save(designWithStature(1700), "");
    } // no discard(): as after a crash
    RecoveryFile next(dir.path());
    QVERIFY(next.leftOver());
    QVERIFY(next.leftOver()->design == designWithStature(1700));
    QCOMPARE(next.leftOver()->designFile, QString());
    QVERIFY(std::abs(next.leftOver()->savedAt.secsTo(QDateTime::currentDateTimeUtc())) < 60);
  }

  void aCleanExitLeavesNothing() {
    QTemporaryDir dir;
    {
      RecoveryFile session(dir.path());
      session.save(designWithStature(1700), "");
      session.discard();
    }
    QVERIFY(!RecoveryFile(dir.path()).leftOver());
  }

  void twoRunningWindowsUseTwoFiles() {
    QTemporaryDir dir;
    RecoveryFile first(dir.path());
    first.save(designWithStature(1700), "");
    RecoveryFile second(dir.path());
    QVERIFY(second.isActive());
    QVERIFY(second.path() != first.path());
    QVERIFY(!second.leftOver()); // the first window is alive: its work is not offered
  }

  void anUnreadableFileIsSetAsideNotOffered() {
    QTemporaryDir dir;
    QString path;
    {
      RecoveryFile session(dir.path());
      path = session.path();
    }
    std::ofstream(path.toStdString()) << "{\"format\": \"mensura-recovery\", \"vers";
    RecoveryFile next(dir.path());
    QVERIFY(!next.leftOver());
    QVERIFY(!QFile::exists(path));
    QVERIFY(QFile::exists(path + ".bad"));
  }

  // kill -9 while the child writes as fast as it can: the file the next start finds is always
  // one complete design the child saved, never a torn one, and restoring it works.
  void killedMidAutosave() {
    QTemporaryDir dir;
    QProcess child;
    child.start(QCoreApplication::applicationFilePath(), {"--autosaving-child", dir.path()});
    QVERIFY(child.waitForStarted());
    int saved = -1;
    while (saved < 200 && child.state() == QProcess::Running) {
      child.waitForReadyRead(5000);
      while (child.canReadLine())
        saved = child.readLine().trimmed().toInt();
    }
    QVERIFY2(saved >= 200, qPrintable(child.readAllStandardError()));
    child.kill(); // SIGKILL
    QVERIFY(child.waitForFinished());
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);

    RecoveryFile next(dir.path()); // takes over the dead child's slot
    QVERIFY(next.leftOver());
    const double stature = next.leftOver()->design.targets.at("stature");
    QVERIFY2(stature >= 1500.0 + saved, qPrintable(QString::number(stature)));
    QCOMPARE(next.leftOver()->design, designWithStature(stature));
    QCOMPARE(next.leftOver()->designFile, QString("/designs/a.mensura-design.json"));

    DesignSession session;
    session.setModel(loadedModel());
    bool shown = false;
    answerOffer("Restore", &shown);
    QVERIFY(offerRestore(nullptr, session, next, *next.leftOver()));
    QVERIFY(shown);
    QCOMPARE(session.design().targets, designWithStature(stature).targets);
    QCOMPARE(session.design().parameters.l, 2.5);
    QCOMPARE(session.undoStack()->count(), 1); // one undo step
  }

  void declinedOfferRemovesTheFile() {
    QTemporaryDir dir;
    { RecoveryFile(dir.path()).save(designWithStature(1700), ""); }
    RecoveryFile next(dir.path());
    QVERIFY(next.leftOver());
    DesignSession session;
    session.setModel(loadedModel());
    bool shown = false;
    answerOffer("Discard", &shown);
    QVERIFY(!offerRestore(nullptr, session, next, *next.leftOver()));
    QVERIFY(shown);
    QVERIFY(session.design().targets.empty());
    QVERIFY(!QFile::exists(next.path()));
  }

  // The autosave follows the edits: a pinned measurement is on disk within the delay, a second
  // edit replaces it, and unpinning everything removes the file.
  void autosaveFollowsTheSession() {
    QTemporaryDir dir;
    RecoveryFile recovery(dir.path());
    DesignSession session;
    session.setModel(loadedModel());
    Autosave autosave(session, recovery);
    autosave.setDesignFile("/designs/b.mensura-design.json");
    const int stature = session.model().measurementSet.indexOf("stature");
    QTest::qWait(2 * Autosave::delayMs);
    QVERIFY(!QFile::exists(recovery.path())); // nothing pinned: nothing to lose

    session.setTarget(stature, 1820.0);
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(recovery.path()), 4 * Autosave::delayMs);
    QCOMPARE(RecoveryFile::read(recovery.path()).design.targets.at("stature"), 1820.0);
    QCOMPARE(RecoveryFile::read(recovery.path()).designFile,
             QString("/designs/b.mensura-design.json"));

    session.setTarget(stature, 1650.0);
    QTRY_COMPARE_WITH_TIMEOUT(RecoveryFile::read(recovery.path()).design.targets.at("stature"),
                              1650.0, 4 * Autosave::delayMs);
    session.resetAll();
    QTRY_VERIFY_WITH_TIMEOUT(!QFile::exists(recovery.path()), 4 * Autosave::delayMs);
  }

  void writeFailureIsReportedNotThrown() {
    QTemporaryDir dir;
    RecoveryFile recovery(dir.path());
    DesignSession session;
    session.setModel(loadedModel());
    Autosave autosave(session, recovery);
    QSignalSpy failed(&autosave, &Autosave::failed);
    QVERIFY(QDir().mkdir(recovery.path())); // a folder where the file goes: rename must fail
    session.setTarget(0, 1000.0);
    autosave.flush();
    QCOMPARE(failed.count(), 1);
    QVERIFY(failed.at(0).at(0).toString().startsWith(recovery.path()));
  }

  // The window's wiring: the left-over design waits for a model, is offered before anything
  // autosaves over it, and a clean finish removes the file.
  void sessionRecoveryOffersOnceTheSessionHasAModel() {
    QTemporaryDir dir;
    { RecoveryFile(dir.path()).save(designWithStature(1710), "/designs/c.mensura-design.json"); }
    DesignSession session;
    SessionRecovery recovery(session, dir.path(), nullptr);
    QVERIFY(recovery.isActive());
    QSignalSpy restored(&recovery, &SessionRecovery::restored);
    bool shown = false;
    recovery.sessionReady(); // no model yet: no offer, no autosave
    QTest::qWait(200);
    QVERIFY(!shown);
    QCOMPARE(RecoveryFile::read(recovery.file().path()).design.targets.at("stature"), 1710.0);

    session.setModel(loadedModel());
    answerOffer("Restore", &shown);
    recovery.sessionReady();
    QVERIFY(shown);
    QCOMPARE(restored.count(), 1);
    QCOMPARE(restored.at(0).at(0).toString(), QString("/designs/c.mensura-design.json"));
    QCOMPARE(session.design().targets.at("stature"), 1710.0);

    // The autosave runs now, under the restored design file.
    const int stature = session.model().measurementSet.indexOf("stature");
    session.setTarget(stature, 1730.0);
    QTRY_COMPARE_WITH_TIMEOUT(RecoveryFile::read(recovery.file().path()).design.targets.at("stature"),
                              1730.0, 4 * Autosave::delayMs);
    QCOMPARE(RecoveryFile::read(recovery.file().path()).designFile,
             QString("/designs/c.mensura-design.json"));
    recovery.finishCleanly();
    QVERIFY(!QFile::exists(recovery.file().path()));
  }

  void sessionRecoveryReportsTheFirstFailureAsFirst() {
    QTemporaryDir dir;
    DesignSession session;
    session.setModel(loadedModel());
    SessionRecovery recovery(session, dir.path(), nullptr);
    QSignalSpy failed(&recovery, &SessionRecovery::autosaveFailed);
    recovery.sessionReady();
    QVERIFY(QDir().mkdir(recovery.file().path())); // the file cannot replace a folder
    session.setTarget(0, 1000.0);
    QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 4 * Autosave::delayMs);
    session.setTarget(0, 1010.0);
    QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 2, 4 * Autosave::delayMs);
    QCOMPARE(failed.at(0).at(1).toBool(), true);
    QCOMPARE(failed.at(1).at(1).toBool(), false);
    QVERIFY(failed.at(0).at(0).toString().startsWith(recovery.file().path()));
  }
};

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--autosaving-child")
    return runAutosavingChild(QString::fromLocal8Bit(argv[2]));
  QApplication app(argc, argv);
  RecoveryFileTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "RecoveryFileTest.moc"
