// The importer and `mensura-cli import-makehuman` on MakeHuman's real data folder. Skips when
// ../shared/data/makehuman is absent.
#include "core/population/makehuman/MakeHumanImporter.h"
#include "core/common/InputError.h"
#include "core/io/Json.h"
#include "core/io/TrainingSetFile.h"
#include "core/population/makehuman/AnsurComparison.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <set>

using namespace mensura;
using namespace mensura::makehuman;

namespace {

const std::filesystem::path sharedDir = MENSURA_SHARED_DATA_DIR;
const std::filesystem::path dataDir = sharedDir / "makehuman";

struct Range {
  const char* measurement;
  double lo, hi; // mm: generous adult ranges
};

// Adult human ranges; ANSUR II's 1st..99th percentiles lie well inside.
const Range humanRanges[] = {
    {"stature", 1400, 2100},
    {"crotch_height", 600, 1050},
    {"foot_length_right", 190, 330},
    {"lower_leg_length_right", 300, 560},
    {"upper_leg_length_right", 300, 560},
    {"upper_body_length", 480, 820},
    {"shoulder_neck_length_right", 70, 210},
    {"upper_arm_length_right", 230, 420},
    {"lower_arm_length_right", 180, 340},
    {"head_neck_length", 180, 330},
    {"arm_length", 400, 720},
    {"head_circumference", 480, 650},
    {"neck_circumference", 260, 520},
    {"chest_circumference", 700, 1500},
    {"waist_circumference", 550, 1500},
    {"buttock_circumference", 750, 1500},
    {"thigh_circumference", 400, 900},
    {"calf_circumference", 250, 550},
    {"biceps_circumference", 180, 520},
    {"wrist_circumference", 120, 230},
    {"knee_circumference_right", 280, 520},
    {"arm_circumference_right", 200, 530},
    {"biacromial_breadth", 300, 500},
};

MakeHumanImportOptions optionsFor(int subjects, std::uint64_t seed) {
  MakeHumanImportOptions o;
  o.dataDir = dataDir;
  o.subjects = subjects;
  o.seed = seed;
  return o;
}

} // namespace

class MakeHumanImporterTest : public QObject {
  Q_OBJECT
private slots:
  void initTestCase() {
    if (!std::filesystem::exists(dataDir / "base.obj"))
      QSKIP(qPrintable("MakeHuman data not found at " + QString::fromStdString(dataDir.string()) +
                       " (MENSURA_SHARED_DATA_DIR/makehuman); CI has it"));
  }

  void importsRegisteredAdultsInHumanRanges() {
    MakeHumanImportReport report;
    const TrainingSet set = importMakeHuman(optionsFor(40, 17), &report);
    QCOMPARE(set.templateMesh.vertexCount(), 13380);
    QCOMPARE(set.templateMesh.faceCount(), 26756);
    QCOMPARE(set.subjects.size(), std::size_t{40});
    QCOMPARE(report.measurements.rows(), 40);
    QVERIFY(report.targetsParsed > 100);
    std::set<std::string> ids;
    int men = 0;
    for (const TrainingSubject& s : set.subjects) {
      QVERIFY(ids.insert(s.id).second);
      QCOMPARE(s.vertices.rows(), 13380);
      QVERIFY(s.vertices.allFinite());
      QVERIFY(s.metadata.at("sex") == "male" || s.metadata.at("sex") == "female");
      men += s.metadata.at("sex") == "male";
      const double age = std::stod(s.metadata.at("age"));
      QVERIFY(age >= 18 && age <= 70);
    }
    QCOMPARE(men, 20);
    QVERIFY(report.measurements.allFinite());
    const MeasurementSet& m = set.measurementSet;
    for (const Range& r : humanRanges) {
      const int k = m.indexOf(r.measurement);
      QVERIFY2(k >= 0, r.measurement);
      for (int i = 0; i < 40; ++i) {
        const double v = report.measurements(i, k);
        QVERIFY2(v >= r.lo && v <= r.hi,
                 qPrintable(QString("%1 of %2 = %3 mm")
                                .arg(r.measurement)
                                .arg(QString::fromStdString(set.subjects[i].id))
                                .arg(v)));
      }
    }
    // Men are taller than women on average, as in ANSUR II (1756 vs 1628 mm).
    double male = 0, female = 0;
    for (int i = 0; i < 40; ++i)
      (report.sexes[i] == Sex::Male ? male : female) +=
          report.measurements(i, m.indexOf("stature")) / 20;
    QVERIFY(male - female > 80 && male - female < 180);
  }

  void sameSeedSameSetOtherSeedOtherSet() {
    const TrainingSet a = importMakeHuman(optionsFor(3, 99));
    const TrainingSet b = importMakeHuman(optionsFor(5, 99)); // subject i does not depend on N
    const TrainingSet c = importMakeHuman(optionsFor(3, 100));
    for (int i = 0; i < 3; ++i) {
      QVERIFY(a.subjects[i].vertices == b.subjects[i].vertices);
      QCOMPARE(a.subjects[i].metadata, b.subjects[i].metadata);
      QVERIFY((a.subjects[i].vertices - c.subjects[i].vertices).cwiseAbs().maxCoeff() > 1.0);
    }
  }

  void missingOrBrokenDataIsAnInputError() {
    QTemporaryDir dir;
    const std::filesystem::path root = dir.path().toStdString();
    MakeHumanImportOptions o = optionsFor(2, 1);
    o.dataDir = root / "nothing-here";
    try {
      importMakeHuman(o);
      QFAIL("no error");
    } catch (const InputError& e) {
      QVERIFY2(QString::fromStdString(e.source()).endsWith("base.obj"), e.what());
    }
    // A folder with the base mesh and macro targets but without the detail targets.
    const std::filesystem::path partial = root / "partial";
    std::filesystem::create_directories(partial / "targets");
    std::filesystem::create_symlink(dataDir / "base.obj", partial / "base.obj");
    for (const char* d : {"macrodetails", "breast"})
      std::filesystem::create_directory_symlink(dataDir / "targets" / d, partial / "targets" / d);
    o.dataDir = partial;
    try {
      importMakeHuman(o);
      QFAIL("no error");
    } catch (const InputError& e) {
      QVERIFY2(QString::fromStdString(e.source()).contains("/targets/"), e.what());
      QVERIFY2(QString::fromStdString(e.reason()).contains("missing"), e.what());
    }
    o.detailModifiers = false; // the macro targets alone are enough then
    QCOMPARE(importMakeHuman(o).subjects.size(), std::size_t{2});
  }

  void writtenSetLoadsBack() {
    QTemporaryDir dir;
    const std::filesystem::path out = std::filesystem::path(dir.path().toStdString()) / "set";
    const TrainingSet set = importMakeHuman(optionsFor(3, 5));
    writeTrainingSet(out, set);
    const TrainingSet loaded = loadTrainingSet(out);
    QCOMPARE(loaded.subjects.size(), std::size_t{3});
    QCOMPARE(loaded.measurementSet.landmarks, set.measurementSet.landmarks);
    QCOMPARE(loaded.measurementSet.parts.size(), set.measurementSet.parts.size());
    QCOMPARE(loaded.measurementSet.measurements.size(), set.measurementSet.measurements.size());
    QCOMPARE(loaded.measurementSet.up, Eigen::Vector3d::UnitY());
    QCOMPARE(loaded.measurementSet.front, Eigen::Vector3d::UnitZ());
    QVERIFY((loaded.subjects[2].vertices - set.subjects[2].vertices).cwiseAbs().maxCoeff() < 1e-9);
  }

  void comparesWithAnsur() {
    if (!std::filesystem::exists(sharedDir / "ansur2" / "ANSUR II MALE Public.csv"))
      QSKIP("ANSUR II data not found under MENSURA_SHARED_DATA_DIR/ansur2");
    MakeHumanImportReport report;
    const TrainingSet set = importMakeHuman(optionsFor(10, 3), &report);
    const auto rows = compareWithAnsur(set.measurementSet, report.measurements, report.sexes,
                                       sharedDir / "ansur2");
    bool sawStature = false;
    for (const AnsurComparisonRow& r : rows) {
      QVERIFY(r.measurement.find("_left") == std::string::npos);
      QCOMPARE(r.population.count, 5);
      if (r.measurement != "stature") continue;
      sawStature = true;
      QCOMPARE(r.ansur.count, r.sex == Sex::Male ? 4082 : 1986); // the public CSVs
      QVERIFY(std::abs(r.ansur.mean - (r.sex == Sex::Male ? 1756.2 : 1628.5)) < 0.1);
    }
    QVERIFY(sawStature);
    const std::string md = comparisonMarkdown(rows);
    QVERIFY(md.find("| stature | stature |") != std::string::npos);
    QVERIFY(md.find("### Men") != std::string::npos && md.find("### Women") != std::string::npos);
  }

  void cliWritesSetAndReport() {
    QTemporaryDir dir;
    const QString out = dir.filePath("cli-set"), report = dir.filePath("report.json");
    QProcess cli;
    cli.start(MENSURA_CLI, {"import-makehuman", "--data", QString::fromStdString(dataDir.string()),
                            "--out", out, "--subjects", "4", "--seed", "8", "--report", report});
    QVERIFY(cli.waitForFinished(120000));
    QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
    QVERIFY(QFile::exists(out + "/manifest.json"));
    const TrainingSet loaded = loadTrainingSet(out.toStdString());
    QCOMPARE(loaded.subjects.size(), std::size_t{4});
    const TrainingSet direct = importMakeHuman(optionsFor(4, 8));
    QVERIFY((loaded.subjects[1].vertices - direct.subjects[1].vertices).cwiseAbs().maxCoeff() <
            1e-9);
    const JsonDocument doc = readJsonFile(report.toStdString());
    QVERIFY(doc.root().get("comparison").size() > 10);

    QProcess bad;
    bad.start(MENSURA_CLI, {"import-makehuman", "--data", dir.filePath("none"), "--out",
                            dir.filePath("x"), "--subjects", "2"});
    QVERIFY(bad.waitForFinished(60000));
    QCOMPARE(bad.exitCode(), 1);
    QVERIFY(bad.readAllStandardError().contains("base.obj"));
  }
};

QTEST_APPLESS_MAIN(MakeHumanImporterTest)
#include "MakeHumanImporterTest.moc"
