// The progress line of the long subcommands. The helper itself with a fake clock: what a line
// says, how often it redraws, that a disabled one writes nothing. Then the real mensura-cli on a
// pseudo-terminal (util-linux `script`): synth, train, import-makehuman, predict --csv --all and
// eval draw their line there, write none of it into a pipe, and --quiet silences it.
#include "app/mensura-cli/ProgressLine.h"

#include "core/io/TrainingSetFile.h"
#include "tests/app/CliRun.h"
#include "tests/core/model/ToyPopulation.h"

#include <QFile>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <cstdio>

using namespace mensura;
using mensura::cli::ProgressLine;

namespace {

using Run = mensura::test::CliRun;

std::string readAll(std::FILE* f) {
  std::rewind(f);
  std::string text;
  for (int c; (c = std::fgetc(f)) != EOF;) text += char(c);
  return text;
}

QString quoted(const QString& word) {
  return "'" + QString(word).replace("'", "'\\''") + "'";
}

// The command on a pseudo-terminal: `script` runs it with stdout and stderr on a terminal and
// copies what the terminal shows to its own stdout.
Run onTerminal(const QStringList& arguments, int timeoutMs = 300000) {
  QString command = quoted(MENSURA_CLI);
  for (const QString& a : arguments) command += " " + quoted(a);
  QProcess process;
  process.start("script", {"-qfec", command, "/dev/null"});
  if (!process.waitForFinished(timeoutMs)) {
    process.kill();
    return {};
  }
  return {process.exitCode(), QString::fromUtf8(process.readAllStandardOutput()),
          QString::fromUtf8(process.readAllStandardError())};
}

} // namespace

class ProgressLineTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString set_, model_, csv_;

  QString file(const QString& name) const { return dir_.filePath(name); }

  // The subcommand draws `line` on a terminal, and neither draws it into a pipe nor on a
  // terminal with --quiet.
  void checkProgress(const QStringList& arguments, const QString& line) {
    const Run terminal = onTerminal(arguments);
    QVERIFY2(terminal.exitCode == 0, qPrintable(terminal.out));
    QVERIFY2(terminal.out.contains("\r" + line), qPrintable(terminal.out));
    QVERIFY(terminal.out.contains("\033[K"));
    const Run quiet = onTerminal(arguments + QStringList{"--quiet"});
    QVERIFY2(quiet.exitCode == 0, qPrintable(quiet.out));
    QVERIFY2(!quiet.out.contains(line) && !quiet.out.contains('\r' + QString("\033[K")),
             qPrintable(quiet.out));
    const Run piped = test::runCli(arguments, 300000);
    QVERIFY2(piped.exitCode == 0, qPrintable(piped.err));
    QVERIFY2(!piped.err.contains('\r') && !piped.err.contains(line), qPrintable(piped.err));
  }

private slots:
  void initTestCase() {
    if (QStandardPaths::findExecutable("script").isEmpty())
      QSKIP("util-linux's script is not installed: no pseudo-terminal to run on");
    set_ = file("toy");
    writeTrainingSet(set_.toStdString(), test::toyTrainingSet(12, 1000, 5));
    model_ = file("toy.mensura-model");
    QCOMPARE(test::runCli({"train", "--set", set_, "--out", model_, "--quiet"}).exitCode, 0);
    csv_ = file("people.csv");
    QFile csv(csv_);
    QVERIFY(csv.open(QIODevice::WriteOnly));
    csv.write("subjectid,stature\n1,1650\n2,1700\n3,1750\n");
  }

  void formatsCountRateAndTimeLeft() {
    QCOMPARE(ProgressLine::format("bodies", 0, 200, 0.0), std::string("bodies  0 / 200"));
    QCOMPARE(ProgressLine::format("bodies", 50, 200, 10.0),
             std::string("bodies  50 / 200  5.00/s  30 s left"));
    QCOMPARE(ProgressLine::format("measuring", 200, 200, 4.0),
             std::string("measuring  200 / 200  50/s"));
    QCOMPARE(ProgressLine::format("meshing the template", 0, 0, 3.0),
             std::string("meshing the template"));
  }

  void redrawsAtMostTenTimesASecondAndAlwaysTheEnd() {
    double now = 100.0;
    std::FILE* out = std::tmpfile();
    {
      ProgressLine line(out, true, [&] { return now; });
      line.update("bodies", 0, 100); // the step starts at 100 s
      for (int i = 1; i <= 100; ++i) {
        now += 0.01; // 100 updates in one second
        line.update("bodies", i, 100);
      }
    }
    const std::string text = readAll(out);
    std::fclose(out);
    const auto draws = std::count(text.begin(), text.end(), '\r');
    QVERIFY2(draws >= 8 && draws <= 12, qPrintable(QString::number(draws)));
    QVERIFY(text.find("\rbodies  100 / 100  100/s\033[K") != std::string::npos);
    QVERIFY(text.ends_with("\n")); // the destructor ends the line
  }

  void disabledWritesNothing() {
    std::FILE* out = std::tmpfile();
    {
      ProgressLine line(out, false, [] { return 0.0; });
      line.update("bodies", 1, 2);
      line.finish();
    }
    QCOMPARE(readAll(out), std::string());
    std::fclose(out);
  }

  void clearErasesTheLine() {
    std::FILE* out = std::tmpfile();
    ProgressLine line(out, true, [] { return 0.0; });
    line.update("pca", 1, 1);
    line.clear();
    line.finish(); // nothing drawn since: no newline
    QCOMPARE(readAll(out), std::string("\rpca  1 / 1\033[K\r\033[K"));
    std::fclose(out);
  }

  void train() {
    checkProgress({"train", "--set", set_, "--out", file("t.mensura-model")}, "measuring  12 / 12");
    // Each step's end is said once (the core reported the last subject twice).
    const Run run = test::runCli({"train", "--set", set_, "--out", file("t.mensura-model")});
    QCOMPARE(run.out.count("measuring done"), 1);
    QCOMPARE(run.out.count("pca done"), 1);
  }

  void synth() {
    checkProgress({"synth", "--out", file("synth"), "--subjects", "3", "--resolution", "low"},
                  "bodies  3 / 3");
  }

  void predictAll() {
    checkProgress({"predict", "--model", model_, "--csv", csv_, "--all", "--out-dir",
                   file("bodies")},
                  "bodies  3 / 3");
  }

  void eval() {
    checkProgress({"eval", "--set", set_, "--holdout", "3", "--samples", "3", "--protocols",
                   "close", "--methods", "fa,pca"},
                  "loading  12 / 12");
  }

  void importMakeHuman() {
    const QString data = QString(MENSURA_SHARED_DATA_DIR) + "/makehuman";
    if (!QFile::exists(data + "/base.obj"))
      QSKIP(qPrintable("no MakeHuman data in " + data));
    checkProgress({"import-makehuman", "--data", data, "--out", file("mh"), "--subjects", "2",
                   "--no-detail"},
                  "bodies  2 / 2");
  }
};

QTEST_GUILESS_MAIN(ProgressLineTest)
#include "ProgressLineTest.moc"
