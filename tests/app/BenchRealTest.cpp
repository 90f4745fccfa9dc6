// Runs the real mensura-cli binary: `bench --suite real` over a small ANSUR-style CSV, with the
// analytic cylinder set's model standing in for both built-in models (copied into the cache the
// command reads, as PredictCommandTest does), so that it needs no population build.
#include "core/population/BuiltInPopulation.h"
#include "tests/app/CliRun.h"

#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>

using namespace mensura;

class BenchRealTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  mensura::test::CliRun run(const QStringList& arguments) {
    QProcess process;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_CACHE_HOME", dir_.filePath("cache"));
    process.setProcessEnvironment(env);
    process.start(MENSURA_CLI, arguments);
    process.waitForFinished(120000);
    return {process.exitCode(), QString::fromUtf8(process.readAllStandardOutput()),
            QString::fromUtf8(process.readAllStandardError())};
  }

private slots:
  void initTestCase() {
    const QString model = dir_.filePath("cylinders.mensura-model");
    const auto train = mensura::test::runCli(
        {"train", "--set", QString(MENSURA_TEST_DATA_DIR) + "/sets/cylinders", "--out", model, "--quiet"});
    QVERIFY2(train.exitCode == 0, qPrintable(train.err));
    const std::filesystem::path models =
        std::filesystem::path(dir_.filePath("cache").toStdString()) / "mensura" / "models";
    std::filesystem::create_directories(models);
    for (const synth::SexMix sex : {synth::SexMix::Female, synth::SexMix::Male})
      std::filesystem::copy_file(model.toStdString(), builtInModelCacheFile(models, sex));
    QFile csv(dir_.filePath("people.csv"));
    QVERIFY(csv.open(QIODevice::WriteOnly));
    csv.write("subjectid,Gender,stature\nann,Female,1150\nbob,Male,1250\ncid,Male,1190\n");
  }

  // Every row in both modes and the sweep, each table with its bodies, errors and worst rows.
  void everyRowInBothModesAndTheSweep() {
    const auto r = run({"bench", "--suite", "real", "--csv", dir_.filePath("people.csv"), "--sweep",
                        "--worst", "2", "--out", dir_.filePath("real.md")});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("## All mapped measurements given\n\n3 bodies"), qPrintable(r.out));
    QVERIFY2(r.out.contains("## Stature, chest, waist and hip given\n\n3 bodies"), qPrintable(r.out));
    // 9 measurements x 4 (-4, -3, +3, +4 SD) x 2 sexes.
    QVERIFY2(r.out.contains("## Sweep: each slider alone\n\n72 bodies"), qPrintable(r.out));
    QVERIFY2(r.out.contains("| stature | 3 |"), qPrintable(r.out));
    QVERIFY2(r.out.contains("- people.csv row 2 (bob): stature"), qPrintable(r.out));
    QVERIFY2(r.out.contains("- sweep: "), qPrintable(r.out));
    QFile md(dir_.filePath("real.md"));
    QVERIFY(md.open(QIODevice::ReadOnly));
    QCOMPARE(QString::fromUtf8(md.readAll()), "# Real people through the built-in models\n\n" + r.out);
  }

  void badModeAndMissingCsvAreClearErrors() {
    auto r = run({"bench", "--suite", "real", "--csv", dir_.filePath("people.csv"), "--mode", "x"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--mode must be all, four or both"), qPrintable(r.err));
    r = run({"bench", "--suite", "real", "--csv", dir_.filePath("none.csv")});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("none.csv"), qPrintable(r.err));
  }
};

QTEST_GUILESS_MAIN(BenchRealTest)
#include "BenchRealTest.moc"
