// The built-in population: deterministic, one topology, closed manifold single-component
// bodies without self-intersections (armpits, between the thighs) up to +-3 SD, and its
// measured statistics against ANSUR II per sex (500 subjects each).
#include "core/population/synthetic/SyntheticPopulation.h"

#include "core/measure/Measurer.h"
#include "core/mesh/MeshTopology.h"
#include "core/mesh/MeshValidation.h"
#include "core/mesh/MeshIntersections.h"

#include "core/eval/MeasurementGaussian.h"
#include "core/io/CsvTable.h"
#include "core/io/MeasurementTargetsFile.h"
#include "core/io/TrainingSetFile.h"
#include "tests/core/population/ExtremeScores.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace mensura;
using namespace mensura::synth;

namespace {

// Resolution of the tests: the low one (12k triangles) keeps them fast; the fitter and the
// sampler are the same at every resolution.
constexpr Resolution testResolution = Resolution::Low;

int componentCount(const TriangleMesh& mesh) {
  const MeshTopology topology(mesh.faces, mesh.vertexCount());
  std::vector<int> label(std::size_t(mesh.vertexCount()), -1);
  int count = 0;
  for (int start = 0; start < mesh.vertexCount(); ++start) {
    if (label[std::size_t(start)] >= 0) continue;
    std::vector<int> stack{start};
    label[std::size_t(start)] = count;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int u : topology.neighbours(v))
        if (label[std::size_t(u)] < 0) {
          label[std::size_t(u)] = count;
          stack.push_back(u);
        }
    }
    ++count;
  }
  return count;
}

std::vector<std::array<int, 2>> selfIntersections(const Vertices& v, const Faces& f) {
  return intersectingTriangles(v, f);
}

// faceSegment: in, per face its segment, to name where the intersections are
void requireSoundBody(const Vertices& v, const Faces& f, const std::vector<int>& faceSegment,
                      const std::string& what) {
  QVERIFY2(v.allFinite(), what.c_str());
  const auto hits = selfIntersections(v, f);
  std::string where;
  for (const auto& h : hits) {
    char at[160];
    std::snprintf(at, sizeof at, " %s/%s at y %.0f mm;",
                  std::string(segmentNames[std::size_t(faceSegment[std::size_t(h[0])])]).c_str(),
                  std::string(segmentNames[std::size_t(faceSegment[std::size_t(h[1])])]).c_str(),
                  v(f(h[0], 0), 1));
    where += at;
  }
  QVERIFY2(hits.empty(), (what + ": intersecting triangles at" + where).c_str());
}

} // namespace

class SynthPopulationTest : public QObject {
  Q_OBJECT
private slots:
  void templateIsAClosedManifoldSphere() {
    const auto t = sharedBodyTemplate(testResolution);
    QCOMPARE(t->mesh.faceCount(), faceBudget(testResolution));
    const MeshValidation check = validateMesh(t->mesh.vertices, t->mesh.faces);
    QVERIFY(check.closed());
    QVERIFY(check.consistentlyOriented());
    QCOMPARE(check.unusedVertices, 0);
    QCOMPARE(componentCount(t->mesh), 1);
    const MeshTopology topology(t->mesh.faces, t->mesh.vertexCount());
    QCOMPARE(t->mesh.vertexCount() - topology.edgeCount() + t->mesh.faceCount(), 2); // genus 0
    requireSoundBody(t->mesh.vertices, t->mesh.faces, t->faceSegment, "template");
  }

  void theCheckerFindsIntersections() {
    // The checker must be able to fail: push the template's left arm into its torso.
    const auto t = sharedBodyTemplate(testResolution);
    Vertices v = t->mesh.vertices;
    const double shoulder = t->landmarkPosition("acromion_left").x();
    for (int i = 0; i < v.rows(); ++i)
      if (v(i, 0) > shoulder - 20 && v(i, 1) < t->landmarkPosition("acromion_left").y() - 80)
        v(i, 0) -= 90.0;
    QVERIFY(!selfIntersections(v, t->mesh.faces).empty());
  }

  void deterministicWithOneTopology() {
    SyntheticOptions options;
    options.subjects = 4;
    options.seed = 7;
    options.resolution = testResolution;
    options.threads = 1;
    const TrainingSet a = generateSyntheticPopulation(options);
    options.threads = 2;
    const TrainingSet b = generateSyntheticPopulation(options);
    options.seed = 8;
    const TrainingSet c = generateSyntheticPopulation(options);
    QCOMPARE(a.subjects.size(), std::size_t(4));
    QVERIFY(a.templateMesh.faces == b.templateMesh.faces);
    for (std::size_t i = 0; i < a.subjects.size(); ++i) {
      QCOMPARE(a.subjects[i].id, b.subjects[i].id);
      QVERIFY(a.subjects[i].vertices == b.subjects[i].vertices); // bit for bit
      QCOMPARE(a.subjects[i].vertices.rows(), Eigen::Index(a.templateMesh.vertexCount()));
      QVERIFY((a.subjects[i].vertices - c.subjects[i].vertices).cwiseAbs().maxCoeff() > 1.0);
      QCOMPARE(a.subjects[i].metadata.at("sex"), std::string(i % 2 ? "male" : "female"));
    }
    // Subject i does not depend on how many are drawn.
    options.seed = 7;
    options.subjects = 2;
    const TrainingSet d = generateSyntheticPopulation(options);
    QVERIFY(d.subjects[1].vertices == a.subjects[1].vertices);
  }

  void sampledSubjectsAreSound() {
    SyntheticOptions options;
    options.subjects = 12;
    options.seed = 3;
    options.resolution = testResolution;
    const TrainingSet set = generateSyntheticPopulation(options);
    const auto t = sharedBodyTemplate(testResolution);
    for (const TrainingSubject& s : set.subjects)
      requireSoundBody(s.vertices, set.templateMesh.faces, t->faceSegment, s.id);
  }

  void extremesWithinThreeSdAreSound_data() {
    QTest::addColumn<int>("resolution");
    QTest::newRow("low") << int(Resolution::Low);
    // The medium template is the GUI's: its mesh differs, and a short heavy man's fit once
    // diverged there only (the neck grew to twice its size, and a jaw fold intersected).
    QTest::newRow("medium") << int(Resolution::Medium);
  }
  void extremesWithinThreeSdAreSound() {
    QFETCH(int, resolution);
    const auto t = sharedBodyTemplate(Resolution(resolution));
    const BodyFitter fitter(*t);
    const Measurer measurer(t->mesh.faces, t->measurementSet);
    for (Sex sex : {Sex::Female, Sex::Male})
      for (const auto& [name, scores] : testing::extremeScores()) {
        const std::string what = std::string(makehuman::toString(sex)) + ", " + name;
        FitReport report;
        const BodyTargets targets = SubjectSampler::targetsFor(sex, scores);
        const Vertices v = fitter.fit(targets, &report);
        requireSoundBody(v, t->mesh.faces, t->faceSegment, what);
        // And it is the body asked for: stature within 1%, and every fitted target within 1%
        // (the fit converged, no parameter ran off against a target the pose cannot reach).
        const double stature = measurer.measure(t->measurementSet.indexOf("stature"), v);
        QVERIFY2(std::abs(stature / targets.values.at("stature") - 1.0) < 0.01, what.c_str());
        QVERIFY2(report.worstRelativeError < 0.01,
                 (what + ": " + report.worstMeasurement + " off by " +
                  std::to_string(100 * report.worstRelativeError) + " %").c_str());
      }
  }

  void cliWritesASetThatTrainAndMeasureAccept() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString set = dir.filePath("set");
    const auto run = [](const QStringList& arguments) {
      QProcess p;
      p.start(MENSURA_CLI, arguments);
      const bool finished = p.waitForFinished(300000);
      const QString output = QString::fromUtf8(p.readAllStandardOutput() + p.readAllStandardError());
      return std::pair{finished && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0, output};
    };
    auto [ok, output] = run({"synth", "--out", set, "--subjects", "6", "--seed", "5", "--sex", "mixed",
                             "--resolution", "low", "--threads", "2"});
    QVERIFY2(ok, qPrintable(output));
    const TrainingSet loaded = loadTrainingSet(set.toStdString());
    QCOMPARE(loaded.subjects.size(), std::size_t(6));
    QCOMPARE(loaded.templateMesh.faceCount(), faceBudget(Resolution::Low));
    QCOMPARE(loaded.subjects[3].metadata.at("sex"), std::string("male"));
    // The same seed through the library gives the same bodies (as written, in double precision).
    SyntheticOptions options;
    options.subjects = 6;
    options.seed = 5;
    options.resolution = Resolution::Low;
    const TrainingSet direct = generateSyntheticPopulation(options);
    QVERIFY((direct.subjects[5].vertices - loaded.subjects[5].vertices).cwiseAbs().maxCoeff() < 1e-9);
    std::tie(ok, output) = run({"train", "--set", set, "--out", dir.filePath("m.mensura-model")});
    QVERIFY2(ok, qPrintable(output));
    QVERIFY(QFileInfo::exists(dir.filePath("m.mensura-model")));
    std::tie(ok, output) = run({"measure", "--set", set, "--mesh", set + "/subjects/synth-00002.ply"});
    QVERIFY2(ok, qPrintable(output));
    QVERIFY2(output.contains("biacromial_breadth"), qPrintable(output));
    // Bad options are refused with a message naming them.
    std::tie(ok, output) = run({"synth", "--out", set, "--resolution", "huge"});
    QVERIFY(!ok);
    QVERIFY2(output.contains("--resolution"), qPrintable(output));
  }

  void matchesAnsurPerSex_data() {
    QTest::addColumn<int>("sex");
    QTest::newRow("female") << int(Sex::Female);
    QTest::newRow("male") << int(Sex::Male);
  }
  void matchesAnsurPerSex() {
#if defined(__SANITIZE_ADDRESS__)
    QSKIP("500 subjects per sex take too long under AddressSanitizer; the Release run checks it");
#endif
    QFETCH(int, sex);
    SyntheticOptions options;
    options.subjects = 500;
    options.seed = 11;
    options.sex = Sex(sex) == Sex::Male ? SexMix::Male : SexMix::Female;
    options.resolution = testResolution;
    SyntheticReport report;
    const TrainingSet set = generateSyntheticPopulation(options, &report);
    // Every subject is the body its sample asked for: each fitted target met within 1 %.
    QVERIFY2(report.worstFitError < 0.01, (report.worstFitMeasurement + " off by " +
                                           std::to_string(100 * report.worstFitError) + " %").c_str());
    const AnsurStatistics& ansur = embeddedAnsurStatistics(Sex(sex));
    const struct {
      const char *measurement, *column;
    } checks[] = {{"stature", "stature"},
                  {"crotch_height", "crotchheight"},
                  {"chest_circumference", "chestcircumference"},
                  {"waist_circumference", "waistcircumference"},
                  {"buttock_circumference", "buttockcircumference"},
                  {"neck_circumference", "neckcircumference"},
                  {"thigh_circumference", "thighcircumference"},
                  {"calf_circumference", "calfcircumference"},
                  {"biceps_circumference", "bicepscircumferenceflexed"},
                  {"biacromial_breadth", "biacromialbreadth"},
                  {"arm_length", "sleeveoutseam"}};
    for (const auto& c : checks) {
      const Eigen::VectorXd x = report.measurements.col(set.measurementSet.indexOf(c.measurement));
      QVERIFY2(x.allFinite(), c.measurement);
      const double mean = x.mean();
      const double sd = std::sqrt((x.array() - mean).square().sum() / double(x.size() - 1));
      const double am = ansur.mean[ansur.column(c.column)], as = ansur.sd[ansur.column(c.column)];
      const QString line = QString("%1: mean %2 vs ANSUR %3, SD %4 vs %5")
                               .arg(c.measurement)
                               .arg(mean, 0, 'f', 1)
                               .arg(am, 0, 'f', 1)
                               .arg(sd, 0, 'f', 1)
                               .arg(as, 0, 'f', 1);
      qInfo().noquote() << line;
      QVERIFY2(std::abs(mean / am - 1.0) <= 0.02, qPrintable(line));
      QVERIFY2(std::abs(sd / as - 1.0) <= 0.20, qPrintable(line));
    }
    // The sleeve outseam is its own measurement, not the sum of the two arm lengths: their
    // difference (the elbow's bend, BodyFitter) spreads as in ANSUR II, except that no body
    // can have it above zero (a triangle), where ANSUR has 1 in 8.
    const auto column = [&](const char* name) {
      return report.measurements.col(set.measurementSet.indexOf(name));
    };
    const Eigen::VectorXd d = column("arm_length") - column("upper_arm_length_right") -
                              column("lower_arm_length_right");
    const Eigen::Vector3d a(1, -1, -1);
    const int ci[] = {ansur.column("sleeveoutseam"), ansur.column("acromionradialelength"),
                      ansur.column("radialestylionlength")};
    double ansurMean = 0.0, ansurVariance = 0.0;
    for (int i = 0; i < 3; ++i) {
      ansurMean += a[i] * ansur.mean[ci[i]];
      for (int j = 0; j < 3; ++j)
        ansurVariance += a[i] * a[j] * ansur.sd[ci[i]] * ansur.sd[ci[j]] * ansur.correlation(ci[i], ci[j]);
    }
    const double dMean = d.mean();
    const double dSd = std::sqrt((d.array() - dMean).square().sum() / double(d.size() - 1));
    const QString line = QString("sleeve - arm lengths: mean %1 vs ANSUR %2, SD %3 vs %4, max %5")
                             .arg(dMean, 0, 'f', 1).arg(ansurMean, 0, 'f', 1)
                             .arg(dSd, 0, 'f', 1).arg(std::sqrt(ansurVariance), 0, 'f', 1)
                             .arg(d.maxCoeff(), 0, 'f', 1);
    qInfo().noquote() << line;
    QVERIFY2(std::abs(dMean - ansurMean) < 3.0, qPrintable(line));
    QVERIFY2(dSd > 0.6 * std::sqrt(ansurVariance), qPrintable(line));
    QVERIFY2(d.maxCoeff() < 0.0, qPrintable(line));

    // Real people lie where the population does: the Mahalanobis distance of ANSUR II's rows
    // on the population's Gaussian of their measurements (one per ANSUR column) is distributed
    // like that of the population's own bodies, median within 1.5 times. With the
    // sleeve outseam left the sum of the arm lengths it was 5.1 times for the men.
    const std::filesystem::path csv = std::filesystem::path(MENSURA_SHARED_DATA_DIR) / "ansur2" /
        (Sex(sex) == Sex::Male ? "ANSUR II MALE Public.csv" : "ANSUR II FEMALE Public.csv");
    if (!std::filesystem::exists(csv)) QSKIP("ANSUR II not found in MENSURA_SHARED_DATA_DIR/ansur2");
    const CsvTable table = CsvTable::read(csv);
    std::vector<int> columns;
    std::vector<std::string> seen;
    for (int i = 0; i < int(set.measurementSet.measurements.size()); ++i) {
      const std::string c = ansurColumnOf(set.measurementSet.measurements[std::size_t(i)]);
      if (c.empty() || std::find(seen.begin(), seen.end(), c) != seen.end()) continue;
      seen.push_back(c);
      columns.push_back(i);
    }
    const Eigen::Index k = Eigen::Index(columns.size());
    Eigen::MatrixXd own(report.measurements.rows(), k);
    for (Eigen::Index j = 0; j < k; ++j) own.col(j) = report.measurements.col(columns[std::size_t(j)]);
    const Eigen::VectorXd mu = own.colwise().mean();
    const Eigen::MatrixXd centred = own.rowwise() - mu.transpose();
    const eval::MeasurementGaussian gaussian(mu, centred.transpose() * centred / double(own.rows() - 1));
    std::vector<double> ownDistance, realDistance;
    for (Eigen::Index i = 0; i < own.rows(); ++i) ownDistance.push_back(gaussian.mahalanobis(own.row(i).transpose()));
    for (std::size_t row = 0; row < table.rowCount(); ++row) {
      const Targets t = targetsFromCsvRow(table, row, set.measurementSet);
      Eigen::VectorXd x(k);
      for (Eigen::Index j = 0; j < k; ++j) x[j] = t[std::size_t(columns[std::size_t(j)])].value();
      realDistance.push_back(gaussian.mahalanobis(x));
    }
    const auto median = [](std::vector<double> v) {
      std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
      return v[v.size() / 2];
    };
    const double ratio = median(realDistance) / median(ownDistance);
    const QString coverage = QString("%1 measurements: Mahalanobis median of %2 ANSUR II rows %3, "
                                     "of the %4 bodies %5, ratio %6")
                                 .arg(k).arg(realDistance.size()).arg(median(realDistance), 0, 'f', 2)
                                 .arg(ownDistance.size()).arg(median(ownDistance), 0, 'f', 2)
                                 .arg(ratio, 0, 'f', 2);
    qInfo().noquote() << coverage;
    QVERIFY2(ratio <= 1.5, qPrintable(coverage));
  }
};

QTEST_GUILESS_MAIN(SynthPopulationTest)
#include "SynthPopulationTest.moc"
