// The population choice: MakeHuman data folders are found in the usual places of a home folder
// (and one that is missing or incomplete is not), the dialog offers what was found and returns
// the choice, and the choice is remembered.
#include "ui/PopulationChoice.h"

#include <QButtonGroup>
#include <QDir>
#include <QFile>
#include <QRadioButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace mensura;
using namespace mensura::ui;

namespace {
void makeDataFolder(const QString& dir, bool withTargets = true) {
  QVERIFY(QDir().mkpath(dir));
  QFile f(QDir(dir).filePath("base.obj"));
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write("v 0 0 0\n");
  if (withTargets) QVERIFY(QDir().mkpath(QDir(dir).filePath("targets")));
}
} // namespace

class PopulationChoiceTest : public QObject {
  Q_OBJECT
private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void makeHumanFoldersAreFoundWhereTheyAre() {
    QTemporaryDir home;
    makeDataFolder(home.filePath("makehuman/v1py3/data"));
    makeDataFolder(home.filePath("Documents/makehuman/v1py3/data"), false); // no targets/
    const QStringList candidates = makeHumanCandidateFolders(home.path());
    QVERIFY(candidates.contains(home.filePath("makehuman/v1py3/data")));
    QVERIFY(candidates.contains(home.filePath("Documents/makehuman/v1py3/data")));
    QVERIFY(candidates.contains("/usr/share/makehuman"));
    const QStringList found = findMakeHumanFolders(candidates);
    QCOMPARE(found, QStringList{QFileInfo(home.filePath("makehuman/v1py3/data")).canonicalFilePath()});
    // None at all in an empty home (and none installed system-wide on this machine).
    QTemporaryDir empty;
    QStringList homeOnly;
    for (const QString& c : makeHumanCandidateFolders(empty.path()))
      if (c.startsWith(empty.path())) homeOnly << c;
    QVERIFY(findMakeHumanFolders(homeOnly).isEmpty());
    QVERIFY(!isMakeHumanDataFolder(home.filePath("nothing here")));
  }

  void theDialogOffersWhatWasFound() {
    QTemporaryDir home;
    const QString data = home.filePath("makehuman/v1py3/data");
    makeDataFolder(data);
    const QStringList found = findMakeHumanFolders(makeHumanCandidateFolders(home.path()));
    PopulationDialog dialog(found, {ModelSource::Kind::BuiltIn, {}, synth::SexMix::Male});
    QCOMPARE(dialog.choice().kind, ModelSource::Kind::BuiltIn);
    QCOMPARE(dialog.choice().sex, synth::SexMix::Male); // the current one is preselected
    QRadioButton* makeHuman = nullptr;
    for (QRadioButton* b : dialog.findChildren<QRadioButton*>())
      if (b->text().contains(QDir::toNativeSeparators(found.front()))) makeHuman = b;
    QVERIFY(makeHuman);
    makeHuman->setChecked(true);
    QCOMPARE(dialog.choice().kind, ModelSource::Kind::MakeHuman);
    QCOMPARE(dialog.choice().path, found.front());
  }

  void theChoiceIsRemembered() {
    QSettings().clear();
    QVERIFY(!rememberedPopulation());
    rememberPopulation({ModelSource::Kind::BuiltIn, {}, synth::SexMix::Female});
    QCOMPARE(rememberedPopulation()->sex, synth::SexMix::Female);
    QTemporaryDir home;
    makeDataFolder(home.filePath("data"));
    rememberPopulation({ModelSource::Kind::MakeHuman, home.filePath("data")});
    QCOMPARE(rememberedPopulation()->kind, ModelSource::Kind::MakeHuman);
    QCOMPARE(rememberedPopulation()->path, home.filePath("data"));
    // A remembered folder that has gone is not offered again.
    QVERIFY(QDir(home.filePath("data")).removeRecursively());
    QVERIFY(!rememberedPopulation());
  }
};

QTEST_MAIN(PopulationChoiceTest)
#include "PopulationChoiceTest.moc"
