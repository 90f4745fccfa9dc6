// Runs the real mensura-cli binary: `train` on the analytic cylinder set of tests/data/sets,
// then `predict` from it, and predict's one-line errors: an unknown measurement
// (listing the valid ones), a negative, absurd or non-numeric value, a missing model and a
// model from another format version, each naming the file, with a non-zero exit.
#include "core/io/Json.h"
#include "core/io/MeshFile.h"
#include "core/population/BuiltInPopulation.h"
#include "tests/app/CliRun.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <filesystem>

using namespace mensura;

namespace {

const QString setDir = QString(MENSURA_TEST_DATA_DIR) + "/sets/cylinders";

using Run = mensura::test::CliRun;

Run cli(const QStringList& arguments) {
  return mensura::test::runCli(arguments);
}

void checkOneLineError(const Run& run, const QString& file, const QString& needle) {
  QVERIFY2(run.exitCode == 1, qPrintable(QString::number(run.exitCode) + " " + run.err));
  QVERIFY2(run.err.endsWith('\n') && run.err.count('\n') == 1, qPrintable(run.err));
  QVERIFY2(run.err.contains(file), qPrintable(run.err));
  QVERIFY2(run.err.contains(needle), qPrintable(run.err));
}

void writeText(const QString& path, const QByteArray& text) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(text);
}

} // namespace

class PredictCommandTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString model_;

  QString file(const QString& name) const { return dir_.filePath(name); }
  Run predictFrom(const QByteArray& json, const QString& name = "m.json") {
    writeText(file(name), json);
    return cli({"predict", "--model", model_, "--measurements", file(name), "--out",
                file("body.ply"), "--quiet"});
  }

private slots:
  void initTestCase() {
    model_ = file("cylinders.mensura-model");
    const Run train = cli({"train", "--set", setDir, "--out", model_, "--quiet"});
    QVERIFY2(train.exitCode == 0, qPrintable(train.err));
    QVERIFY(QFile::exists(model_));
  }

  void predictsAndReportsEveryMeasurement() {
    // c2 of the set: radius 100 (a 12-gon), height 1200.
    writeText(file("c2.json"), R"({"units":"mm","values":{"stature":1200}})");
    const Run run = cli({"predict", "--model", model_, "--measurements", file("c2.json"), "--out",
                         file("c2.ply"), "--report", file("c2-report.json"), "--quiet"});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    QCOMPARE(run.out, QString());
    const TriangleMesh body = readMesh(file("c2.ply").toStdString());
    QCOMPARE(body.vertices.rows(), 62);
    const double top = body.vertices.col(1).maxCoeff() - body.vertices.col(1).minCoeff();
    QVERIFY2(std::abs(top - 1200.0) < 0.05, qPrintable(QString::number(top)));

    const JsonDocument report = readJsonFile(file("c2-report.json").toStdString());
    const JsonNode root = report.root();
    QCOMPARE(root.get("format").asString(), std::string("mensura-report")); // the designer's too
    QCOMPARE(root.get("version").asNumber(), 2.0);
    QCOMPARE(root.get("method").asString(), std::string("full"));
    const JsonNode list = root.get("measurements");
    QCOMPARE(list.size(), std::size_t{9});
    bool sawStature = false;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const JsonNode m = list.at(i);
      if (m.get("name").asString() != "stature") {
        QCOMPARE(m.get("source").asString(), std::string("inferred"));
        QVERIFY(m.get("inferredSd").asNumber() >= 0.0); // 0 where stature fixes it
        continue;
      }
      sawStature = true;
      QCOMPARE(m.get("source").asString(), std::string("set"));
      QCOMPARE(m.get("target").asNumber(), 1200.0);
      QCOMPARE(m.get("error").asNumber(), m.get("achieved").asNumber() - 1200.0);
      QVERIFY(std::abs(m.get("error").asNumber()) < 0.05);
    }
    QVERIFY(sawStature);
    for (const char* stage : {"featureAnalysis", "stage1", "stage2"})
      QVERIFY(root.get("stages").get(stage).get("ms").asNumber() >= 0.0);
  }

  // scan -> measure -> predict with no conversion: measure --json's output is a targets file.
  void predictsFromWhatMeasureWrites() {
    const Run measured = cli({"measure", "--set", setDir, "--mesh", setDir + "/subjects/c2.ply",
                              "--json"});
    QVERIFY2(measured.exitCode == 0, qPrintable(measured.err));
    writeText(file("measured.json"), measured.out.toUtf8());
    const Run run = cli({"predict", "--model", model_, "--measurements", file("measured.json"),
                         "--out", file("measured.ply"), "--report", file("measured-report.json"),
                         "--quiet"});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    const JsonDocument report = readJsonFile(file("measured-report.json").toStdString());
    const JsonNode list = report.root().get("measurements");
    for (std::size_t i = 0; i < list.size(); ++i) // every measurement was a target, and is met
      QVERIFY2(list.at(i).get("source").asString() == "set" &&
                   std::abs(list.at(i).get("error").asNumber()) < 0.5,
               list.at(i).get("name").asString().c_str());
  }

  // Every termination criterion is settable; the report records the ones used.
  void terminationCriteriaAreSettable_data() {
    QTest::addColumn<QStringList>("options");
    QTest::addColumn<QList<double>>("expected"); // gradient, energy, length, misfit share
    const double paperEnergy = 1e8 * 2.220446049250313e-16;
    QTest::newRow("defaults") << QStringList{} << QList<double>{1e-8, paperEnergy, 1e-3, 0.01};
    QTest::newRow("paper-stop") << QStringList{"--paper-stop"}
                                << QList<double>{1e-8, paperEnergy, 0.0, 0.0};
    QTest::newRow("all four")
        << QStringList{"--gradient-tolerance", "1e-6", "--energy-tolerance", "1e-10",
                       "--length-tolerance", "0.01", "--misfit-share", "0.05"}
        << QList<double>{1e-6, 1e-10, 0.01, 0.05};
  }
  void terminationCriteriaAreSettable() {
    QFETCH(QStringList, options);
    QFETCH(QList<double>, expected);
    writeText(file("c2.json"), R"({"units":"mm","values":{"stature":1200}})");
    const Run run = cli(QStringList{"predict", "--model", model_, "--measurements",
                                    file("c2.json"), "--out", file("c2.ply"), "--report",
                                    file("stop.json"), "--quiet"} +
                        options);
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    const JsonDocument report = readJsonFile(file("stop.json").toStdString());
    const JsonNode par = report.root().get("parameters");
    QCOMPARE(par.get("gradientTolerance").asNumber(), expected[0]);
    QCOMPARE(par.get("relativeEnergyTolerance").asNumber(), expected[1]);
    QCOMPARE(par.get("lengthTolerance").asNumber(), expected[2]);
    QCOMPARE(par.get("misfitShare").asNumber(), expected[3]);
    const JsonNode list = report.root().get("measurements");
    for (std::size_t i = 0; i < list.size(); ++i)
      if (list.at(i).get("name").asString() == "stature")
        QVERIFY(std::abs(list.at(i).get("error").asNumber()) < 0.05);
  }

  // The table says what its * means.
  void theLegendSaysInferredValuesAreNotTargets() {
    writeText(file("c2.json"), R"({"units":"mm","values":{"stature":1200}})");
    const Run run = cli({"predict", "--model", model_, "--measurements", file("c2.json"), "--out",
                         file("legend.ply")});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    QVERIFY2(run.out.contains("* inferred, not a target"), qPrintable(run.out));
    QVERIFY(run.out.contains("*"));
  }

  // Exports in other formats, units and axes; the unit in the file; glTF's fixed metres.
  void exportsInOtherUnitsAndAxes() {
    writeText(file("c2.json"), R"({"units":"mm","values":{"stature":1200}})");
    const QStringList base{"predict", "--model", model_, "--measurements", file("c2.json"),
                           "--quiet"};
    Run run = cli(base + QStringList{"--out", file("c2.stl"), "--units", "cm", "--up", "z"});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    const TriangleMesh stl = readMesh(file("c2.stl").toStdString());
    const double tall = stl.vertices.col(2).maxCoeff() - stl.vertices.col(2).minCoeff();
    QVERIFY2(std::abs(tall - 120.0) < 0.01, qPrintable(QString::number(tall))); // cm, along z
    run = cli(base + QStringList{"--out", file("c2.obj"), "--units", "in"});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    QFile obj(file("c2.obj"));
    QVERIFY(obj.open(QIODevice::ReadOnly));
    const QByteArray text = obj.readAll();
    QVERIFY(text.contains("\n# units: in\n# up: +y\n"));
    QCOMPARE(text.count("\nvn "), 62);
    run = cli(base + QStringList{"--out", file("c2.glb")});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    QVERIFY(QFile(file("c2.glb")).size() > 62 * 36);
    checkOneLineError(cli(base + QStringList{"--out", file("mm.glb"), "--units", "mm"}),
                      file("mm.glb"), "glTF is always in metres with +Y up");
    QVERIFY(!QFile::exists(file("mm.glb")));
    const Run badUnit = cli(base + QStringList{"--out", file("x.ply"), "--units", "yd"});
    QCOMPARE(badUnit.exitCode, 2);
    QVERIFY2(badUnit.err.contains("--units must be mm, cm, m or in"), qPrintable(badUnit.err));
    // Every row of a CSV as glTF.
    writeText(file("two.csv"), "subjectid,stature\na,1150\nb,1250\n");
    run = cli({"predict", "--model", model_, "--csv", file("two.csv"), "--all", "--out-dir",
               file("glbs"), "--format", "glb", "--quiet"});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    QVERIFY(QFile::exists(file("glbs/a.glb")) && QFile::exists(file("glbs/b.glb")));
  }

  // Without --model the built-in model of the body's sex predicts: --sex, else the row's
  // Gender, else the targets file's "sex", else mixed. The cache is seeded with the test model
  // under the built-in names, so nothing is generated here.
  void withoutAModelTheBuiltInModelOfTheBodysSexPredicts() {
    QTemporaryDir cacheHome;
    const std::filesystem::path models =
        std::filesystem::path(cacheHome.path().toStdString()) / "mensura" / "models";
    std::filesystem::create_directories(models);
    for (const synth::SexMix sex : {synth::SexMix::Female, synth::SexMix::Male, synth::SexMix::Mixed})
      std::filesystem::copy_file(model_.toStdString(), builtInModelCacheFile(models, sex));
    const auto run = [&](const QStringList& arguments) {
      QProcess process;
      QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
      env.insert("XDG_CACHE_HOME", cacheHome.path());
      process.setProcessEnvironment(env);
      process.start(MENSURA_CLI, arguments);
      process.waitForFinished(60000);
      return Run{process.exitCode(), QString::fromUtf8(process.readAllStandardOutput()),
                 QString::fromUtf8(process.readAllStandardError())};
    };
    writeText(file("people.csv"), "subjectid,Gender,stature\na,Female,1150\nb,Male,1250\n");
    const QStringList row{"predict", "--csv", file("people.csv"), "--out", file("p.ply"), "--row"};
    Run r = run(row + QStringList{"1"});
    QVERIFY2(r.exitCode == 0 && r.err.contains("the built-in female model"), qPrintable(r.err));
    r = run(row + QStringList{"2"});
    QVERIFY2(r.exitCode == 0 && r.err.contains("the built-in male model"), qPrintable(r.err));
    r = run(row + QStringList{"2", "--sex", "mixed"});
    QVERIFY2(r.exitCode == 0 && r.err.contains("the built-in mixed model"), qPrintable(r.err));
    // Every row, each through its own sex's model.
    r = run({"predict", "--csv", file("people.csv"), "--all", "--out-dir", file("people")});
    QVERIFY2(r.exitCode == 0 && r.err.contains("the built-in female model") &&
                 r.err.contains("the built-in male model"),
             qPrintable(r.err));
    QVERIFY(QFile::exists(file("people/a.ply")) && QFile::exists(file("people/b.ply")));
    writeText(file("sex.json"), R"({"units":"mm","sex":"male","values":{"stature":1200}})");
    r = run({"predict", "--measurements", file("sex.json"), "--out", file("s.ply")});
    QVERIFY2(r.exitCode == 0 && r.err.contains("the built-in male model"), qPrintable(r.err));
    writeText(file("nosex.json"), R"({"units":"mm","values":{"stature":1200}})");
    r = run({"predict", "--measurements", file("nosex.json"), "--out", file("s.ply")});
    QVERIFY2(r.exitCode == 0 && r.err.contains("the built-in mixed model"), qPrintable(r.err));
    r = run({"predict", "--measurements", file("nosex.json"), "--out", file("s.ply"), "--sex", "x"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--sex must be female, male or mixed"), qPrintable(r.err));
  }

  // The report says whether the body passed every plausibility check, and each check.
  void theReportJudgesTheBody() {
    writeText(file("c2.json"), R"({"units":"mm","values":{"stature":1200}})");
    const Run run = cli({"predict", "--model", model_, "--measurements", file("c2.json"), "--out",
                         file("judged.ply"), "--report", file("judged.json"), "--quiet"});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    const JsonDocument report = readJsonFile(file("judged.json").toStdString());
    const JsonNode plausibility = report.root().get("plausibility");
    QVERIFY(plausibility.get("plausible").asBool());
    QCOMPARE(plausibility.get("selfIntersections").asNumber(), 0.0);
    QVERIFY(plausibility.get("checks").size() >= 3);
    QVERIFY(report.root().get("stages").get("stage2").get("lambda").asNumber() >= 0.1);
  }

  // Targets no training body could have together predict, with a warning and the report's list.
  void contradictoryTargetsAreWarnedAbout() {
    // Every cylinder's mid height is half its stature.
    writeText(file("odd.json"), R"({"units":"mm","values":{"stature":1200,"mid_height":1000}})");
    const Run run = cli({"predict", "--model", model_, "--measurements", file("odd.json"), "--out",
                         file("odd.ply"), "--report", file("odd-report.json"), "--quiet"});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    QVERIFY2(run.err.contains("the targets contradict each other") &&
                 run.err.contains("stature 1200.0 mm is 1.20 times mid_height 1000.0 mm"),
             qPrintable(run.err));
    const JsonDocument report = readJsonFile(file("odd-report.json").toStdString());
    QCOMPARE(report.root().get("contradictions").size(), std::size_t{1});
    // One person's targets: no warning.
    writeText(file("fine.json"), R"({"units":"mm","values":{"stature":1200,"mid_height":600}})");
    const Run fine = cli({"predict", "--model", model_, "--measurements", file("fine.json"),
                          "--out", file("fine.ply"), "--quiet"});
    QVERIFY2(fine.exitCode == 0 && fine.err.isEmpty(), qPrintable(fine.err));
  }

  void badTolerancesAreUsageErrors() {
    writeText(file("c3.json"), R"({"units":"mm","values":{"stature":1200}})");
    const QStringList base{"predict", "--model", model_, "--measurements", file("c3.json"),
                           "--out", file("c3.ply")};
    for (const QStringList& bad :
         {QStringList{"--gradient-tolerance", "-1"}, QStringList{"--energy-tolerance", "x"},
          QStringList{"--paper-stop", "--misfit-share", "0.1"}}) {
      const Run run = cli(base + bad);
      QCOMPARE(run.exitCode, 2);
      QVERIFY2(run.err.contains("--"), qPrintable(run.err));
      QCOMPARE(run.err.trimmed().count('\n'), 0);
    }
  }

  void unknownMeasurementListsTheValidNames() {
    const Run run = predictFrom(R"({"units":"mm","values":{"statur":1200}})");
    checkOneLineError(run, file("m.json"), "\"values.statur\" is not a measurement of this model");
    for (const char* name : {"stature", "mid_height", "chord", "waist", "ring_composite"})
      QVERIFY2(run.err.contains(name), qPrintable(run.err));
    QVERIFY(run.err.contains("valid names"));
  }

  void negativeAbsurdAndNonNumericValues() {
    checkOneLineError(predictFrom(R"({"units":"mm","values":{"stature":-5}})"), file("m.json"),
                      "must be positive");
    checkOneLineError(predictFrom(R"({"units":"mm","values":{"stature":0}})"), file("m.json"),
                      "must be positive");
    checkOneLineError(predictFrom(R"({"units":"mm","values":{"stature":4000}})"), file("m.json"),
                      "absurd");
    // Within 3 m but far outside what the model was trained on.
    checkOneLineError(predictFrom(R"({"units":"m","values":{"chord":2.9}})"), file("m.json"),
                      "absurd for this model");
    checkOneLineError(predictFrom(R"({"units":"mm","values":{"stature":"tall"}})"),
                      file("m.json"), "must be a number");
    checkOneLineError(predictFrom(R"({"units":"mm","values":{"stature":1e999}})"),
                      file("m.json"), "");
    checkOneLineError(predictFrom(R"({"units":"furlong","values":{"stature":1200}})"),
                      file("m.json"), "units");
    checkOneLineError(predictFrom(R"({"units":"mm","values":{"stature":1200)"), file("m.json"),
                      "");
    QVERIFY(!QFile::exists(file("body.ply")));
  }

  void missingModel() {
    writeText(file("ok.json"), R"({"units":"mm","values":{"stature":1200}})");
    const Run run = cli({"predict", "--model", file("absent.mensura-model"), "--measurements",
                         file("ok.json"), "--out", file("x.ply")});
    checkOneLineError(run, file("absent.mensura-model"), "file not found");
    const Run folder = cli({"predict", "--model", dir_.path(), "--measurements", file("ok.json"),
                            "--out", file("x.ply")});
    checkOneLineError(folder, dir_.path(), "folder");
  }

  void modelFromAnotherVersionOrDamaged() {
    QFile in(model_);
    QVERIFY(in.open(QIODevice::ReadOnly));
    const QByteArray bytes = in.readAll();
    writeText(file("ok.json"), R"({"units":"mm","values":{"stature":1200}})");
    const auto predictWith = [&](const QString& model) {
      return cli({"predict", "--model", model, "--measurements", file("ok.json"), "--out",
                  file("x.ply")});
    };
    QByteArray old = bytes;
    old[8] = 1; // the u32 format version after the 8 magic bytes
    old[9] = old[10] = old[11] = 0;
    writeText(file("old.mensura-model"), old);
    checkOneLineError(predictWith(file("old.mensura-model")), file("old.mensura-model"),
                      "model format version 1");

    QByteArray flipped = bytes;
    flipped[bytes.size() / 2] = char(flipped[bytes.size() / 2] ^ 0x40);
    writeText(file("flipped.mensura-model"), flipped);
    checkOneLineError(predictWith(file("flipped.mensura-model")), file("flipped.mensura-model"),
                      "checksum");

    writeText(file("text.mensura-model"), "not a model at all\n");
    checkOneLineError(predictWith(file("text.mensura-model")), file("text.mensura-model"),
                      "not a Mensura model");
  }

  void badCsvCellNamesFileLineAndColumn() {
    writeText(file("rows.csv"), "subjectid,stature\n1,1200\n2,-3\n");
    const Run run = cli({"predict", "--model", model_, "--csv", file("rows.csv"), "--row", "2",
                         "--out", file("x.ply")});
    checkOneLineError(run, file("rows.csv"), "stature");
    QVERIFY2(run.err.contains("must be positive"), qPrintable(run.err));
    const Run all = cli({"predict", "--model", model_, "--csv", file("rows.csv"), "--all",
                         "--out-dir", file("rows")});
    checkOneLineError(all, file("rows.csv"), "must be positive");
  }
};

QTEST_APPLESS_MAIN(PredictCommandTest)
#include "PredictCommandTest.moc"
